<?xml version="1.0"?>
<!-- A 6-joint serial arm (not iCub): the second robot of the library tests
     and of the README example. Base welded by the user; task frame: hand. -->
<robot name="six_joint_arm">
  <link name="base">
    <inertial><mass value="2.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="shoulder">
    <inertial><origin xyz="0 0 0.05"/><mass value="1.2"/><inertia ixx="0.004" iyy="0.004" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base"/><child link="shoulder"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_1_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_1_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
  <link name="upper_arm">
    <inertial><origin xyz="0 0 0.15"/><mass value="1.0"/><inertia ixx="0.008" iyy="0.008" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="shoulder"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_2_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_2"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_2_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
  <link name="forearm">
    <inertial><origin xyz="0 0 0.12"/><mass value="0.7"/><inertia ixx="0.004" iyy="0.004" izz="0.0006" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_3_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_3"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_3_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
  <link name="wrist_1">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.3"/><inertia ixx="0.0003" iyy="0.0003" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="forearm"/><child link="wrist_1"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_4_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_4"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_4_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
  <link name="wrist_2">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.25"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="wrist_1"/><child link="wrist_2"/>
    <origin xyz="0 0 0.06"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_5_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_5"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_5_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
  <link name="hand">
    <inertial><origin xyz="0 0 0.04"/><mass value="0.2"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="wrist_2"/><child link="hand"/>
    <origin xyz="0 0 0.06"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="3"/><dynamics damping="0.05"/>
  </joint>
  <transmission name="joint_6_transmission"><type>transmission_interface/SimpleTransmission</type><joint name="joint_6"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="joint_6_motor"><hardwareInterface>EffortJointInterface</hardwareInterface></actuator></transmission>
</robot>
