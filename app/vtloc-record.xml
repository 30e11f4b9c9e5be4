<application>
  <!-- Records a running simulation (app/vtloc-simulation.xml or vtloc-thesis.xml) in YARP's
       dataset format: vtloc-recorder connects itself from each listed port (again if one
       restarts) and writes recordings/trial/<port folder>/{info.log,data.log}, as
       yarpdatadumper would. With the simulation running:
         vtloc-manager --application app/vtloc-record.xml --run
       then `stop` on /vtloc-recorder/rpc (or stop the application) closes the files; replay
       with app/vtloc-replay.xml, vtloc-player or YARP's yarpdataplayer. -->
  <name>vtloc record</name>
  <description>vtloc-recorder writing the simulator's outputs to recordings/trial</description>
  <version>1.0</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>

  <module>
    <name>vtloc-recorder</name>
    <parameters>--from vtloc-recorder.ini --output_dir recordings --session trial --point_cloud_ports /vtloc-simulator/cloud:o --ports "/vtloc-simulator/contacts:o /vtloc-simulator/velocity:o /vtloc-simulator/ground_truth:o /vtloc-simulator/right_hand/state:o"</parameters>
    <node>localhost</node>
  </module>
</application>
