<application>
  <!-- The thesis scene in simulation feeding the localizer: vtloc-simulator publishes the
       object's cloud, the fingertip contacts and the pushing fingertip's velocity; the localizer
       reads them. With a name server running (vtloc-server):
         vtloc-manager --application app/vtloc-simulation.xml --run --connect
       then `localize` on /vtloc-localizer/rpc; /vtloc-simulator/ground_truth:o carries the
       true pose. The hand's phases need vtloc-controller: see app/vtloc-thesis.xml.
       vtloc-viewer draws the estimate, the true pose, the cloud and the contacts: send
       `snapshot scene.png` to /vtloc-viewer/rpc (PNGs go to its output_dir, here the manager's
       working directory; --period 0.2 would record frames to frames/). -->
  <name>vtloc simulation</name>
  <description>vtloc-simulator (thesis scene) feeding vtloc-localizer, drawn by vtloc-viewer</description>
  <version>1.0</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>

  <module>
    <name>vtloc-simulator</name>
    <parameters>--from simulator.ini</parameters>
    <node>localhost</node>
  </module>

  <module>
    <name>vtloc-localizer</name>
    <parameters>--from localizer.ini --context vtloc</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="20.0">/vtloc-simulator/cloud:o</port>
    </dependencies>
    <!-- vtloc-manager starts it again if it crashes (yarpmanager warns "Unrecognized tag" and goes on) -->
    <ensure><restart>on-failure</restart></ensure>
  </module>

  <module>
    <name>vtloc-viewer</name>
    <parameters>--from viewer.ini --context vtloc</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="20.0">/vtloc-simulator/cloud:o</port>
    </dependencies>
    <!-- vtloc-manager starts it again if it crashes (yarpmanager warns "Unrecognized tag" and goes on) -->
    <ensure><restart>on-failure</restart></ensure>
  </module>

  <connection>
    <from>/vtloc-simulator/cloud:o</from>
    <to>/vtloc-localizer/cloud:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/contacts:o</from>
    <to>/vtloc-localizer/contacts:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/velocity:o</from>
    <to>/vtloc-localizer/velocity:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-localizer/estimate:o</from>
    <to>/vtloc-viewer/estimate:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/ground_truth:o</from>
    <to>/vtloc-viewer/truth:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/cloud:o</from>
    <to>/vtloc-viewer/cloud:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/contacts:o</from>
    <to>/vtloc-viewer/contacts:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/right_hand/state:o</from>
    <to>/vtloc-viewer/hand:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
