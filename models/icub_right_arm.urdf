<?xml version="1.0" encoding="utf-8"?>
<!--
  Generated from icub-models 3.2.0 iCubGazeboV2_5 by `trajadv model`
  with the robot option set to arm and the out option set to models/ (see models/LICENSE.md), i.e.
    python -c "from pathlib import Path; from trajadv_drake.robots import icub_arm, icub_model; icub_model.generate(Path('models'), icub_arm.LIMB)"
  Do not edit by hand.

  Derived from the iCub model of the robotology/icub-models project,
  Copyright Istituto Italiano di Tecnologia (IIT), licensed under the
  Creative Commons Attribution-ShareAlike 4.0 International licence
  (CC BY-SA 4.0, https://creativecommons.org/licenses/by-sa/4.0/).
  Changes: subset to the right arm, collisions and gazebo tags removed,
  meshes converted from STL to OBJ, transmissions added.
  This derived model is released under the same licence.
-->
<robot name="icub_right_arm">
  <link name="chest">
    <inertial>
      <origin xyz="0.000188619190735 0.07309099999999999 -0.047238100000000005" rpy="0 0 0" />
      <mass value="7.638" />
      <inertia ixx="0.043032487861801666" ixy="2.9107538880437883e-05" ixz="0.00018198522994852988" iyy="0.04408357255482159" iyz="-0.0004291064091076428" izz="0.026056324991143805" />
    </inertial>
    <visual>
      <origin xyz="0 0.09280000000000001 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_chest_bb_prt-binary.obj" />
      </geometry>
      <material name="chest_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="-0.012265601413295815 3.200000000000425e-05 -0.003210642904490607" rpy="0 0 0" />
      <mass value="0.114862" />
      <inertia ixx="0.01" ixy="-1.65173e-08" ixz="-3.55626e-06" iyy="0.01" iyz="-6.13337e-08" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.09900792530759175 0 -0.026529248755802246" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_shoulder_1_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="-0.12001599980926501 0.09280000000000001 0.007969299999999999" rpy="0 -0.523598883792035 3.141592653589793" />
    <axis xyz="-0.965925926173269 0.0 0.25881927552505174" />
    <parent link="chest" />
    <child link="r_shoulder_1" />
    <limit effort="50000" lower="-1.6667894356545847" upper="0.17453292519943295" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="-0.021414170943809915 0.00027172527255134304 -0.019440234453461297" rpy="0 0 0" />
      <mass value="0.238162" />
      <inertia ixx="0.01" ixy="-1.12091e-07" ixz="1.02574e-05" iyy="0.01" iyz="1.19785e-06" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.10658780856753214 2.3191471541783582e-07 -0.04073921211753291" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_shoulder_2_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="-0.007580465732273667 0 0.014210246363868029" rpy="-0.2705976115829963 -0.252680154648383 -1.5015568003498745" />
    <axis xyz="-0.258819 -2.0285226262510233e-17 -0.965926" />
    <parent link="r_shoulder_1" />
    <child link="r_shoulder_2" />
    <limit effort="50000" lower="0.0" upper="2.8064894372068823" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_shoulder_3">
    <inertial>
      <origin xyz="-0.026762076687111974 -6.999999999979245e-06 0.014699920771321831" rpy="0 0 0" />
      <mass value="0.35913" />
      <inertia ixx="0.01" ixy="3.60361e-07" ixz="4.94445e-05" iyy="0.01" iyz="2.65919e-07" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.13193387916408805 0 -0.03535156676465449" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_upper_arm_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_3_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="-0.025346071323150046 2.3275042730641626e-07 -0.0053876480645656255" rpy="-0.2526895461750575 0.008518618321396994 0.06703988914196896" />
    <axis xyz="0.9659258438815126 -2.220446049250313e-16 -0.2588189794466167" />
    <parent link="r_shoulder_2" />
    <child link="r_shoulder_3" />
    <limit effort="50000" lower="-0.6457718232379019" upper="1.3962634015954636" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="-0.006087 0.0001260000000000011 0.029312099999999987" rpy="0 1.30899700696774 0" />
      <mass value="0.745104" />
      <inertia ixx="0.000509527" ixy="1.19292e-06" ixz="-1.17426e-05" iyy="0.000668487" iyz="1.13363e-06" izz="0.000599254" />
    </inertial>
    <visual>
      <origin xyz="-0.014999999999999994 0 -0.19329999999999997" rpy="0 1.30899700696774 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_elbow_prt-binary.obj" />
      </geometry>
      <material name="r_upper_arm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_arm_ft_sensor" type="fixed">
    <origin xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
    <parent link="r_shoulder_3" />
    <child link="r_upper_arm" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_elbow_1">
    <inertial>
      <origin xyz="-0.006739129328428656 0.018801899999999996 -0.004657692361536201" rpy="0 0 0" />
      <mass value="0.267903" />
      <inertia ixx="0.01" ixy="7.36974e-06" ixz="-1.04536e-05" iyy="0.01" iyz="3.92498e-06" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.25939046331664584 0.022499899999999948 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_elbow_prosup_prt-binary.obj" />
      </geometry>
      <material name="r_elbow_1_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 -0.022499900000000003 0.07925999999999998" rpy="0 1.3089970069677397 0" />
    <axis xyz="2.220446049250313e-16 1.0000000000000002 0.0" />
    <parent link="r_upper_arm" />
    <child link="r_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="-0.04043911338861204 -0.00032799999999999496 0.005327334483865201" rpy="0 0 0" />
      <mass value="0.6347" />
      <inertia ixx="0.000370044" ixy="-1.65419e-06" ixz="0.00010538" iyy="0.000672279" iyz="1.1456e-06" izz="0.000553637" />
    </inertial>
    <visual>
      <origin xyz="0.29688696737542175 0 -0.07955060152271212" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_forearm_prt-binary.obj" />
      </geometry>
      <material name="r_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_wrist_prosup" type="revolute">
    <origin xyz="-0.0384624299026574 0.022499900000000017 -0.0052231681940338075" rpy="0 0 0" />
    <axis xyz="0.9659258438815126 -2.220446049250313e-16 -0.2588189794466167" />
    <parent link="r_elbow_1" />
    <child link="r_forearm" />
    <limit effort="50000" lower="-1.0471975511965976" upper="1.0471975511965976" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_wrist_1">
    <inertial>
      <origin xyz="0.0009861019555474082 -0.0011759999999999826 0.004101327367239241" rpy="0 0 0" />
      <mass value="0.0362615" />
      <inertia ixx="0.01" ixy="-3.10462e-08" ixz="-9.44554e-07" iyy="0.01" iyz="-1.59685e-07" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.40039217624844703 -7.0000000000763896e-06 -0.1047483045162671" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_wrist_pitch_prt-binary.obj" />
      </geometry>
      <material name="r_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="-0.1035052088730253 7.000000000020878e-06 0.02519770299355497" rpy="0 0 0" />
    <axis xyz="0.2588189794466167 0.0 0.9659258438815124" />
    <parent link="r_forearm" />
    <child link="r_wrist_1" />
    <limit effort="50000" lower="-1.3962634015954636" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="-0.0646681637170268 0.005600200000000041 0.022681294091780244" rpy="0 0 0" />
      <mass value="0.248289" />
      <inertia ixx="0.01" ixy="-2.3536e-06" ixz="3.61526e-05" iyy="0.01" iyz="2.07146e-05" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.39975806974880285 0.019492899999999924 -0.1071148228337768" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_arm/sim_sea_2-5_r_hand_prt-binary.obj" />
      </geometry>
      <material name="r_hand_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="0.0006341064996442103 -0.0194999 0.002366518317509704" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -1.0000000000000002 0.0" />
    <parent link="r_wrist_1" />
    <child link="r_hand" />
    <limit effort="50000" lower="-0.3490658503988659" upper="0.4363323129985824" velocity="50000" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <transmission name="r_shoulder_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_shoulder_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_shoulder_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_shoulder_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_shoulder_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_shoulder_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_shoulder_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_shoulder_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_shoulder_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_elbow_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_elbow">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_elbow_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_wrist_prosup_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_wrist_prosup">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_wrist_prosup_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_wrist_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_wrist_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_wrist_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_wrist_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_wrist_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_wrist_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
