<!-- The coupled DEM-MBD run over topics: mbd_node (time, the multibody), dem_node (the soil bin),
     robot_state_publisher (joint_states -> /tf) and, with gui:=true, rviz.
       vp_launch coupled.launch                  the towed-wheel case
       vp_launch coupled.launch case:=bench_wheel duration:=0.2 gui:=true
     vp_launch (scripts/vp_launch) exits with the run's status and keeps rviz open after the run;
     plain `roslaunch virtual_planter coupled.launch ...` runs the same, but ends everything when
     mbd_node or dem_node ends and always exits 0 (roslaunch's own rule).
     Arguments (empty: the case file's value):
       case       a case of config/cases/ (file name without .yaml); case_file:=PATH for another
       speed      mbd.drive.speed, e.g. 1.11 or "1.11 m/s" (cases with a drive)
       duration   simulated time, e.g. 0.2 or "200 ms"
       shape      mbd.seed_meter.shape, a shape of the seeds file (cases with a seed meter)
       output     the run's folder (default: output/coupled/<case> under the current directory)
       cache      folder of the settled beds (default: output/beds under the current directory)
       bed_seed   dem.bed.seed, the bed's random seed (replicates of a run on another bed)
       gui        true: rviz with rviz:=FILE (default config/rviz/<case>.rviz)
       resume     true: continue the run in output:= from its newest complete checkpoint (the
                  case's checkpoint_interval; coupling/run_checkpoint.hpp) with the same
                  arguments; the outputs end as an uninterrupted run's
     The case is checked first (vp_resolve_case: one line naming the file, key or argument)
     and loaded into a cleared /coupling namespace, so no key of an earlier run on the same
     master is left in it. -->
<launch>
  <arg name="case" default="towed_wheel"/>
  <arg name="case_file" default="$(find virtual_planter)/config/cases/$(arg case).yaml"/>
  <arg name="speed" default=""/>
  <arg name="duration" default=""/>
  <arg name="shape" default=""/>
  <arg name="output" default="$(optenv PWD .)/output/coupled/$(arg case)"/>
  <arg name="cache" default="$(optenv PWD .)/output/beds"/>
  <arg name="bed_seed" default=""/>
  <arg name="gui" default="false"/>
  <arg name="rviz" default="$(find virtual_planter)/config/rviz/$(arg case).rviz"/>
  <arg name="startup_timeout" default="600"/>
  <arg name="step_timeout" default="60"/>
  <arg name="resume" default="false"/>
  <!-- The nodes whose checkpoints make one complete (sowing.launch adds metrics). -->
  <arg name="checkpoint_parts" default="mbd dem"/>

  <param name="use_sim_time" value="true"/>
  <!-- Read by vp_launch for its last line. -->
  <param name="/vp_run/output" value="$(arg output)"/>
  <param name="robot_description"
         command="$(find virtual_planter)/scripts/vp_exec vp_resolve_case $(arg case_file)
                  --package-root $(find virtual_planter) --speed '$(arg speed)'
                  --duration '$(arg duration)' --shape '$(arg shape)'"/>
  <group ns="coupling" clear_params="true">
    <rosparam command="load" file="$(arg case_file)"/>
    <param if="$(eval speed != '')" name="mbd/drive/speed" value="$(arg speed)"/>
    <param if="$(eval duration != '')" name="duration" value="$(arg duration)"/>
    <param if="$(eval shape != '')" name="mbd/seed_meter/shape" value="$(arg shape)"/>
    <param name="dem/cache" value="$(arg cache)"/>
    <param if="$(eval bed_seed != '')" name="dem/bed/seed" value="$(arg bed_seed)"/>
  </group>

  <node name="mbd_node" pkg="virtual_planter" type="mbd_node" output="screen" required="true">
    <param name="output_dir" value="$(arg output)"/>
    <param name="startup_timeout" value="$(arg startup_timeout)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="checkpoint_parts" value="$(arg checkpoint_parts)"/>
  </node>
  <node name="dem_node" pkg="virtual_planter" type="dem_node" output="screen" required="true">
    <param name="output_dir" value="$(arg output)"/>
    <param name="startup_timeout" value="$(arg startup_timeout)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="checkpoint_parts" value="$(arg checkpoint_parts)"/>
  </node>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <node if="$(arg gui)" name="rviz" pkg="rviz" type="rviz" args="-d $(arg rviz)"/>
</launch>
