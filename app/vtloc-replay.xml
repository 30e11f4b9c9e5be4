<application>
  <!-- Replays a recorded simulation (app/vtloc-record.xml's recordings/trial) into a fresh
       localizer and viewer: vtloc-player opens the recorded ports (/vtloc-simulator/cloud:o, ...)
       and sends each message at its recorded time. With a name server and no live simulator:
         vtloc-manager --application app/vtloc-replay.xml --run --connect
       then `play` on /vtloc-player/rpc (also pause, stop, seek T, speed F, loop on|off,
       status). To replay beside a live simulator add `prefix /replay` to the player's
       parameters and connect from /replay/vtloc-simulator/... instead. -->
  <name>vtloc replay</name>
  <description>vtloc-player replaying recordings/trial into vtloc-localizer and vtloc-viewer</description>
  <version>1.0</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>

  <module>
    <name>vtloc-player</name>
    <parameters>--from vtloc-player.ini --dir recordings/trial</parameters>
    <node>localhost</node>
  </module>

  <module>
    <name>vtloc-localizer</name>
    <parameters>--from localizer.ini --context vtloc</parameters>
    <node>localhost</node>
    <ensure><restart>on-failure</restart></ensure>
  </module>

  <module>
    <name>vtloc-viewer</name>
    <parameters>--from viewer.ini --context vtloc</parameters>
    <node>localhost</node>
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
</application>
