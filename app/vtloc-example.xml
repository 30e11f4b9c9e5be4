<application>
  <!-- A small runnable vtloc application: the localizer, and a reader that prints its
       estimates (vtloc read, like `yarp read`). With a name server running:
         VTLOC_CONF_DIR=$PWD/conf vtloc-manager --application app/vtloc-example.xml --run --connect
       then send a cloud to /vtloc-localizer/cloud:i and `localize` to /vtloc-localizer/rpc. -->
  <name>vtloc example</name>
  <description>the localizer and a reader of its estimates</description>
  <version>0.2</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>
  <var name="conf">$ENV{VTLOC_CONF_DIR}</var>

  <module>
    <name>vtloc-localizer</name>
    <parameters>--from localizer.ini --context vtloc</parameters>
    <node>localhost</node>
    <environment>VTLOC_CONF_DIR=${conf}</environment>
  </module>

  <module>
    <name>vtloc</name>
    <parameters>read /demo/estimate:i</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="60.0">/vtloc-localizer/estimate:o</port>
    </dependencies>
  </module>

  <connection>
    <from>/demo/sensor/cloud:o</from>
    <to>/vtloc-localizer/cloud:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-localizer/estimate:o</from>
    <to>/demo/estimate:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
