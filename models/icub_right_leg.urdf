<?xml version="1.0" encoding="utf-8"?>
<!--
  Generated from icub-models 3.2.0 iCubGazeboV2_5 by `trajadv model`
  with the out option set to models/ (see models/LICENSE.md), i.e.
    python -c "from pathlib import Path; from trajadv_drake.robots import icub_leg, icub_model; icub_model.generate(Path('models'), icub_leg.LIMB)"
  Do not edit by hand.

  Derived from the iCub model of the robotology/icub-models project,
  Copyright Istituto Italiano di Tecnologia (IIT), licensed under the
  Creative Commons Attribution-ShareAlike 4.0 International licence
  (CC BY-SA 4.0, https://creativecommons.org/licenses/by-sa/4.0/).
  Changes: subset to the right leg, collisions and gazebo tags removed,
  meshes converted from STL to OBJ, transmissions added.
  This derived model is released under the same licence.
-->
<robot name="icub_right_leg">
  <link name="root_link">
    <inertial>
      <origin xyz="0.02488209999999999 0.00010394699999999017 -0.04408060000000001" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <mass value="5.09143" />
      <inertia ixx="0.0139679" ixy="-5.93488e-06" ixz="-1.55458e-05" iyy="0.0202112" iyz="-0.00170968" izz="0.0249124" />
    </inertial>
    <visual>
      <origin xyz="-0.036399999999999995 0 0.032" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_root_link_prt-binary.obj" />
      </geometry>
      <material name="root_link_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="r_hip_1">
    <inertial>
      <origin xyz="-0.0005145000000000149 -0.038075299999999986 -7.099999999998774e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.919978" />
      <inertia ixx="0.000404268" ixy="-1.26852e-06" ixz="1.11055e-06" iyy="0.000574741" iyz="-7.69474e-07" izz="0.000580025" />
    </inertial>
    <visual>
      <origin xyz="0.04285150000011213 0.025999999999999232 0.1519129999999679" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_hip_1_prt-binary.obj" />
      </geometry>
      <material name="r_hip_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0.006451499999999992 0.025999999999999968 -0.11991299999999999" rpy="0 0 -3.141592653589793" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="root_link" />
    <child link="r_hip_1" />
    <limit effort="55.5" lower="-0.7853981633974483" upper="2.3387411976724017" velocity="5.1" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="-0.0009315000000000018 8.09999999998312e-06 -0.04480899999999996" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.413242" />
      <inertia ixx="0.00046914" ixy="-4.76597e-08" ixz="7.12496e-08" iyy="0.000277108" iyz="3.3401e-06" izz="0.000303891" />
    </inertial>
    <visual>
      <origin xyz="0.04285149980937101 0.07010000000000424 0.15191299999996632" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_hip_2_prt-binary.obj" />
      </geometry>
      <material name="r_hip_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 -0.04409999999999998 0" rpy="0 0 0" />
    <axis xyz="-0.9999999999999998 0.0 -2.220446049250313e-16" />
    <parent link="r_hip_1" />
    <child link="r_hip_2" />
    <limit effort="37.0" lower="-0.3490658503988659" upper="2.0943951023931953" velocity="7.64" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_hip_3">
    <inertial>
      <origin xyz="-0.00012300000000000505 -0.0002822999999999992 0.008718000000000031" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <mass value="0.126212" />
      <inertia ixx="0.01" ixy="2.67901e-07" ixz="-4.41463e-09" iyy="0.01" iyz="3.32338e-08" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 -0.07009999189999992 -0.22621299999996644" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_upper_thigh_prt-binary.obj" />
      </geometry>
      <material name="r_hip_3_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_leg_ft_sensor" type="fixed">
    <origin xyz="-0.0009362999999999941 1.3899999999969492e-05 -0.07429999999999995" rpy="3.141592653589793 0 0" />
    <parent link="r_hip_2" />
    <child link="r_hip_3" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_leg">
    <inertial>
      <origin xyz="0.0033999999999999933 -2.9100000000018e-05 -0.078954" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.8035" />
      <inertia ixx="0.006477514229987116" ixy="0.0001295794295884975" ixz="5.482050947393938e-06" iyy="0.0014593786411035647" iyz="-0.0001366130868747447" izz="0.006467208238130081" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999190000003 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_thigh_prt-binary.obj" />
      </geometry>
      <material name="r_upper_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 0.014399999999999996" rpy="-3.141592653589793 0 0" />
    <axis xyz="0.0 -2.220446049250313e-16 -0.9999999999999998" />
    <parent link="r_hip_3" />
    <child link="r_upper_leg" />
    <limit effort="37.0" lower="-1.3962634015954636" upper="1.3962634015954636" velocity="7.64" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_lower_leg">
    <inertial>
      <origin xyz="0.0012363999999999917 -0.003513100000000033 -0.08879400000000004" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.472" />
      <inertia ixx="0.00423993167477533" ixy="0.00022881454885381036" ixz="-5.556464594531433e-05" iyy="0.0015209504344685463" iyz="-0.0002641329792432387" izz="0.004573585842061655" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999200000007 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_shank_prt-binary.obj" />
      </geometry>
      <material name="r_lower_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.14582499999999995" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="r_upper_leg" />
    <child link="r_lower_leg" />
    <limit effort="37.0" lower="-2.1642082724729685" upper="0.06981317007977318" velocity="7.64" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0.01514359999999999 -0.000868600000000011 4.199999999998649e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.6803" />
      <inertia ixx="0.0004046188489317631" ixy="7.498192869450776e-07" ixz="-3.013494676905822e-05" iyy="0.00044863365466369986" iyz="2.5726697409005395e-06" izz="0.00030823593913944066" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999200000011 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_ankle_prt-binary.obj" />
      </geometry>
      <material name="r_ankle_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.20049999999999996" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 0.9999999999999998 0.0" />
    <parent link="r_lower_leg" />
    <child link="r_ankle_1" />
    <limit effort="37.0" lower="-0.6108652381980153" upper="0.6108652381980153" velocity="7.64" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_ankle_2">
    <inertial>
      <origin xyz="0.0011445999999999956 3.599999999992498e-06 -0.03852" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.265122" />
      <inertia ixx="0.01" ixy="-4.74606e-08" ixz="4.94571e-08" iyy="0.01" iyz="-4.29975e-06" izz="0.01" />
    </inertial>
    <visual>
      <origin xyz="0.043787799618642 0.07008610019070811 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_foot_prt-binary.obj" />
      </geometry>
      <material name="r_ankle_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="-0.9999999999999998 0.0 -2.220446049250313e-16" />
    <parent link="r_ankle_1" />
    <child link="r_ankle_2" />
    <limit effort="37.0" lower="-0.4363323129985824" upper="0.4363323129985824" velocity="7.64" />
    <dynamics damping="1.0" friction="0.0" />
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.033600099999999994 0.005371899999999999 -0.001146999999999898" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <mass value="0.382866" />
      <inertia ixx="0.00120946" ixy="3.74585e-07" ixz="-5.78759e-05" iyy="0.00141439" iyz="-7.80325e-06" izz="0.000273599" />
    </inertial>
    <visual>
      <origin xyz="0.04720901500000001 -0.07009999199999985 -0.6474380002860779" rpy="-1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="meshes/sim_sea_2-5_r_sole_prt-binary.obj" />
      </geometry>
      <material name="r_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <joint name="r_foot_ft_sensor" type="fixed">
    <origin xyz="-0.003500000000000003 0 -0.0605" rpy="3.141592653589793 0 0" />
    <parent link="r_ankle_2" />
    <child link="r_foot" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_sole" />
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0.003500000000000003 0 0.0040000000000000036" rpy="-3.141592653589793 0 0" />
    <parent link="r_foot" />
    <child link="r_sole" />
    <dynamics damping="0.1" />
  </joint>
  <transmission name="r_hip_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_hip_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_hip_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_hip_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_hip_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_hip_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_hip_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_hip_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_hip_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_knee">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_knee_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_ankle_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_ankle_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_ankle_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="r_ankle_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="r_ankle_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="r_ankle_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
