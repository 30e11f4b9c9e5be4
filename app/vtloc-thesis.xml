<application>
  <!-- The thesis experiment in simulation, as processes: vtloc-simulator is the world and the
       robot (its right hand behind right_hand/state:o and right_hand/command:i), vtloc-localizer
       the filter, vtloc-controller the control module that runs the phases and drives the
       localizer over its RPC, vtloc-gtruth-tracker the ground truth from the marker board in
       the simulator's camera images (as in the real set-up), vtloc-viewer the 3D view. With a name server running
       (vtloc-server):
         vtloc-manager --application app/vtloc-thesis.xml --run --connect
         vtloc rpc /vtloc-controller/rpc      (or yarp rpc; type help, run translation, ...)
       A bridge to a real robot that speaks the robot ports replaces vtloc-simulator. -->
  <name>vtloc thesis</name>
  <description>Simulator (world and robot), localizer, controller and viewer of the thesis experiment</description>
  <version>1.0</version>
  <authors>
    <author email="vtloc@example.org">vtloc developers</author>
  </authors>

  <module>
    <name>vtloc-simulator</name>
    <parameters>--from simulator.ini --rgb::enabled true</parameters>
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
    <name>vtloc-controller</name>
    <parameters>--from controller.ini</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="20.0">/vtloc-simulator/right_hand/state:o</port>
      <port timeout="60.0">/vtloc-localizer/rpc</port>
    </dependencies>
  </module>

  <module>
    <name>vtloc-gtruth-tracker</name>
    <parameters>--from gtruth-tracker.ini</parameters>
    <node>localhost</node>
    <dependencies>
      <port timeout="20.0">/vtloc-simulator/camera/rgb:o</port>
    </dependencies>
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

  <!-- The robot: its state to the controller, the controller's commands to it. -->
  <connection>
    <from>/vtloc-simulator/right_hand/state:o</from>
    <to>/vtloc-controller/state:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-controller/command:o</from>
    <to>/vtloc-simulator/right_hand/command:i</to>
    <protocol>tcp</protocol>
  </connection>

  <!-- The localizer's inputs: cloud, contacts, and the hand's motion from the encoders. -->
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

  <!-- The ground truth of the real set-up: the camera's images to the board tracker. -->
  <connection>
    <from>/vtloc-simulator/camera/rgb:o</from>
    <to>/vtloc-gtruth-tracker/image:i</to>
    <protocol>tcp</protocol>
  </connection>

  <!-- The viewer: estimate, ground truth, cloud, contacts. -->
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
  <!-- The viewer's hand, the tracker's pose and the camera image under the overlay. -->
  <connection>
    <from>/vtloc-simulator/right_hand/state:o</from>
    <to>/vtloc-viewer/hand:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-gtruth-tracker/pose:o</from>
    <to>/vtloc-viewer/tracker:i</to>
    <protocol>tcp</protocol>
  </connection>
  <connection>
    <from>/vtloc-simulator/camera/rgb:o</from>
    <to>/vtloc-viewer/image:i</to>
    <protocol>tcp</protocol>
  </connection>
</application>
