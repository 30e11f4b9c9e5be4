<application>
  <!-- vtloc-manager (or yarpmanager) application: the localizer and the connections from the
       sensors that feed it. The sensor port names are placeholders for whatever publishes a
       cloud (yarp::sig::PointCloud<DataXYZ> or a Bottle of points), the fingertip contacts and
       the hand velocity; a connection whose source does not exist yet is reported and retried
       until the connect timeout. A name server must be running (vtloc-server).
         vtloc-manager --application app/vtloc-localization.xml --run --connect -->
  <name>vtloc localization</name>
  <description>vtloc-localizer fed by a depth camera, fingertip contacts and hand velocity</description>
  <version>1.0</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>

  <module>
    <name>vtloc-localizer</name>
    <parameters>--from localizer.ini --context vtloc</parameters>
    <node>localhost</node>
  </module>

  <connection>
    <from>/depthCamera/cloud:o</from>
    <to>/vtloc-localizer/cloud:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/right_hand/contacts:o</from>
    <to>/vtloc-localizer/contacts:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/right_hand/fingertip/velocity:o</from>
    <to>/vtloc-localizer/velocity:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
