<!-- A sowing scenario over ROS: the seeding unit (urdf/planter.urdf: springs, depth stop, drive,
     seed meter and seed tube) through the soil bin of config/scenarios/<scenario>.yaml, mbd_node
     and dem_node in lock-step, metrics_node (the seed events, displacements, spacing and furrow
     profiles, live on metrics/...), robot_state_publisher and, with gui:=true, rviz.
       vp_launch sowing.launch                                  quick, 1.11 m/s, horse_tooth
       vp_launch sowing.launch scenario:=quick speed:=1.47 shape:=wedge gui:=true output:=DIR
     scenario   a file of config/scenarios/ without .yaml (scenario_file:=PATH for another)
     speed      forward speed, m/s (the study's 0.75, 1.11, 1.47)
     shape      seed shape of config/seeds.yaml: horse_tooth, spherical, wedge, irregular, or
                mix (the four in turn)
     output     default output/<scenario>/<speed>_<shape> under the current directory
     record     true: rosbag record writes <output>/run.bag (seed states, /tf, /tf_static, /clock,
                joint_states, the soil cloud, the body wrenches, the case, the metrics results
                and markers); play it back with playback.launch bag:=<output>/run.bag, and
                recompute the metrics with plots by vp_report <output>/run.bag
     resume     true: continue the run in output:= from its newest complete checkpoint (the
                scenario's checkpoint_interval), with the same arguments; coupling.csv,
                joints.csv, seeds.csv and the metrics end as an uninterrupted run's. With
                record:=true the resumed part is recorded in run_resumed.bag (the killed
                recorder's part stays in run.bag.active; rosbag reindex makes it readable)
     duration, cache, bed_seed, gui, rviz, startup_timeout, step_timeout: as coupled.launch.
     Outputs: coupling.csv (every body's state and wrench per step: the parts' draught),
     joints.csv, seeds.csv (every seed's trajectory), metrics.json and metrics.csv (every
     seed's events and displacements, the spacing figures, the furrow profiles), summary.json
     and inputs/. -->
<launch>
  <arg name="scenario" default="quick"/>
  <arg name="scenario_file" default="$(find virtual_planter)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="speed" default="1.11"/>
  <arg name="shape" default="horse_tooth"/>
  <arg name="duration" default=""/>
  <arg name="output" default="$(optenv PWD .)/output/$(arg scenario)/$(arg speed)_$(arg shape)"/>
  <arg name="cache" default="$(optenv PWD .)/output/beds"/>
  <arg name="gui" default="false"/>
  <arg name="rviz" default="$(find virtual_planter)/config/rviz/$(arg scenario).rviz"/>
  <arg name="startup_timeout" default="600"/>
  <arg name="step_timeout" default="60"/>
  <arg name="record" default="false"/>
  <arg name="bed_seed" default=""/>
  <arg name="resume" default="false"/>
  <arg name="bag" value="$(eval output + ('/run_resumed.bag' if resume else '/run.bag'))"/>
  <include file="$(find virtual_planter)/launch/coupled.launch">
    <arg name="case" value="$(arg scenario)"/>
    <arg name="case_file" value="$(arg scenario_file)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="shape" value="$(arg shape)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="cache" value="$(arg cache)"/>
    <arg name="bed_seed" value="$(arg bed_seed)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="startup_timeout" value="$(arg startup_timeout)"/>
    <arg name="step_timeout" value="$(arg step_timeout)"/>
    <arg name="resume" value="$(arg resume)"/>
    <arg name="checkpoint_parts" value="mbd dem metrics"/>
  </include>
  <!-- Not required: vp_launch stops it (SIGINT: it writes what it has queued and closes the
       bag) once the simulation nodes have ended. -->
  <node if="$(arg record)" name="record" pkg="rosbag" type="record"
        args="--output-name=$(arg bag) --tcpnodelay /dem/seed_states /tf /tf_static
              /clock /joint_states /dem/soil_cloud /dem/seed_markers /coupling/body_wrenches
              /metrics/case /metrics/seed_events /metrics/displacements /metrics/spacing
              /metrics/furrow /metrics/markers"/>
  <node name="metrics_node" pkg="virtual_planter" type="metrics_node" output="screen"
        required="true">
    <param name="output_dir" value="$(arg output)"/>
    <param name="startup_timeout" value="$(arg startup_timeout)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="checkpoint_parts" value="mbd dem metrics"/>
  </node>
</launch>
