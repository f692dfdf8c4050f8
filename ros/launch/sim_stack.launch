<!-- The simulated van and the car computer: sim (the scenario's plant, world,
     sensors, faults, driver; /clock), stack (stack::Stack on the sim's raw
     sensors: localisation, perception, planning, control, supervisor), hmi
     (space picker, MANUAL/AUTO); optionally can_bridge and RViz. Select a space:
     click it in RViz (Interact tool), rostopic pub -1 /select_space std_msgs/String B05,
     or a 2D Nav Goal near it.
     Arguments: scenario (the sim's: a scenario file of config/scenarios), stack
     (the car computer's: a stack file), lot (the parking lot both sides know),
     rate (real-time factor), rviz, mode (the HMI's first mode: AUTO, or MANUAL
     for a scenario whose driver drives first), direction (into the space),
     mpc_time_cap (> 0: the MPC's cap per solve, no step deadline), lockstep_wait,
     search_tree, can (true: the commands go through the drive-by-wire gate of the
     can_bridge node and a CAN bus, a socketcand hub on 127.0.0.1:can_port that the
     sim joins as the rig), can_port. -->
<launch>
  <arg name="scenario" default="$(find autodrive)/config/scenarios/reverse_parking.yaml"/>
  <arg name="stack" default="$(find autodrive)/config/stack.yaml"/>
  <arg name="lot" default="$(find autodrive)/maps/parking_lot.lot.yaml"/>
  <arg name="rate" default="1.0"/>
  <arg name="rviz" default="false"/>
  <arg name="mode" default="AUTO"/>
  <arg name="driver_presses_auto" default="false"/>  <!-- true: the sim's driver sets AUTO at the handover -->
  <arg name="mpc_time_cap" default="0"/>  <!-- > 0: the MPC's wall-clock cap per solve [s] -->
  <arg name="lockstep_wait" default="1.0"/>  <!-- wall seconds the sim waits for a command -->
  <arg name="direction" default="reverse"/>  <!-- auto, forward, reverse: the shipped scenarios park reverse-in -->
  <arg name="search_tree" default="false"/>  <!-- true: /planner/search_tree after each plan -->
  <arg name="can" default="false"/>
  <arg name="can_port" default="29536"/>
  <param name="/use_sim_time" value="true"/>

  <node pkg="autodrive" type="sim" name="sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg rate)"/>
    <param name="lockstep_wait_s" value="$(arg lockstep_wait)"/>
    <param name="driver_presses_auto" value="$(arg driver_presses_auto)"/>
    <param if="$(arg can)" name="hub_port" value="$(arg can_port)"/>
    <param if="$(arg can)" name="rig_bus" value="socketcand://127.0.0.1:$(arg can_port)/can0"/>
  </node>
  <node if="$(arg can)" pkg="autodrive" type="can_bridge" name="can_bridge" output="screen" required="true">
    <param name="stack" value="$(arg stack)"/>
    <param name="bus" value="socketcand://127.0.0.1:$(arg can_port)/can0"/>
  </node>
  <node pkg="autodrive" type="stack" name="stack" output="screen" required="true">
    <param name="stack" value="$(arg stack)"/>
    <param name="lot" value="$(arg lot)"/>
    <param name="direction" value="$(arg direction)"/>
    <param name="mpc_time_cap_s" value="$(arg mpc_time_cap)"/>
    <param name="search_tree" value="$(arg search_tree)"/>
  </node>
  <node pkg="autodrive" type="hmi" name="hmi" output="screen" required="true">
    <param name="lot" value="$(arg lot)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find autodrive)/ros/rviz/autodrive.rviz"/>
</launch>
