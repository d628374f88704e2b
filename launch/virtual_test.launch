<!-- One virtual calibration test (include/virtual_planter/calib/): slip, repose or probe.
       vp_launch virtual_test.launch test:=slip
       vp_launch virtual_test.launch test:=probe output:=/tmp/probe
     (vp_launch: the run's exit status and a last line "run complete: outputs in ..."; plain
     roslaunch works too). output defaults to output/virtual_test/<test> under the current
     directory.
     It writes <output>/curve.csv, result.json and inputs/ and prints the result. `extra` holds
     more arguments of vp_virtual_test, e.g. extra:="- -set soil_steel.static_friction=0.6"
     without the blank between the dashes (XML comments cannot hold two dashes). -->
<launch>
  <arg name="test" default="slip"/>
  <arg name="config" default="$(find virtual_planter)/config/calib/$(arg test)_test.yaml"/>
  <arg name="output" default="$(optenv PWD .)/output/virtual_test/$(arg test)"/>
  <arg name="extra" default=""/>
  <!-- Read by vp_launch for its last line. -->
  <param name="/vp_run/output" value="$(arg output)"/>
  <node name="virtual_test" pkg="virtual_planter" type="vp_virtual_test" output="screen"
        required="true" args="$(arg test) $(arg config) --output $(arg output) $(arg extra)"/>
</launch>
