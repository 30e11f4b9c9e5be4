<application><name>self</name>
  <module><name>m</name><prefix>/p</prefix><environment>A=1;B=2</environment></module>
  <application><name>self</name><prefix>/again</prefix></application>
</application>
