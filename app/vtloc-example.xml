<application>
  <!-- A minimal vtloc application for yarpmanager or vtloc's own manager. The modules are
       placeholders until the vtloc daemons exist; the layout is the real one. -->
  <name>vtloc example</name>
  <description>simulated sensor feeding the localizer</description>
  <version>0.1</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>
  <var name="conf">$ENV{VTLOC_CONF_DIR}</var>

  <module>
    <name>vtloc-sim</name>
    <parameters>--from sim.ini --context vtloc</parameters>
    <node>localhost</node>
    <prefix>/demo</prefix>
    <environment>VTLOC_CONF_DIR=${conf}</environment>
  </module>

  <module>
    <name>vtloc-localizer</name>
    <parameters>--from localizer.ini --context vtloc</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="10.0">/demo/sim/cloud:o</port>
    </dependencies>
  </module>

  <connection>
    <from>/demo/sim/cloud:o</from>
    <to>/localizer/cloud:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/demo/sim/contacts:o</from>
    <to>/localizer/contacts:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
