<application>
  <name>outer</name>
  <var name="robot">icubSim</var>
  <module><name>top</name><parameters>--robot ${robot}</parameters>
    <ensure><wait when="start">1.5</wait><wait when="stop">3</wait></ensure></module>
  <application><name>inner</name><prefix>/r1</prefix></application>
  <application><name>inner</name><prefix>/r2</prefix></application>
  <connection persist="true" qos="level:HIGH"><output external="true">/${robot}/a</output>
    <input>/b</input></connection>
</application>
