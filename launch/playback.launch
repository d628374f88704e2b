<!-- Plays a run's bag (sowing.launch record:=true) into rviz: the machine moving (/tf from the
     bag, the URDF for its meshes), the soil cloud, the seeds with their metrics markers (paths,
     t1-t4 lines, labels, furrow contours).
       vp_launch playback.launch bag:=output/quick/1.11_horse_tooth/run.bag [rate:=0.5]
     bag    the bag file
     rate   playback speed factor (rosbag play -r), default 1
     urdf   the robot description shown (default: the run's inputs/robot_description.urdf beside
            the bag)
     rviz   the viewer's config (default config/rviz/quick.rviz)
     gui    false: play only (tests, headless recording of other topics)
     rosbag play is the launch's simulation node: vp_launch ends the run when the bag has played
     ("run complete") and keeps rviz open. -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1"/>
  <arg name="urdf" default="$(eval (arg('bag').rsplit('/', 1)[0] if '/' in arg('bag') else '.') + '/inputs/robot_description.urdf')"/>
  <arg name="rviz" default="$(find virtual_planter)/config/rviz/quick.rviz"/>
  <arg name="gui" default="true"/>
  <param name="use_sim_time" value="true"/>
  <!-- Read by vp_launch for its last line. -->
  <param name="/vp_run/output" value="$(arg bag)"/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <node name="play" pkg="rosbag" type="play" required="true"
        args="--clock --rate=$(arg rate) $(arg bag)"/>
  <node if="$(arg gui)" name="rviz" pkg="rviz" type="rviz" args="-d $(arg rviz)"/>
</launch>
