<?xml version="1.0" encoding="utf-8"?>
<!--
  Generated from icub-models 3.2.0 iCubGenova04 by `trajadv model`
  with the robot option set to icub (see models/LICENSE.md), i.e.
    python -c "from pathlib import Path; from trajadv_drake.robots import icub_whole_body; icub_whole_body.generate(Path('models'))"
  Do not edit by hand.

  Derived from the iCub model of the robotology/icub-models project,
  Copyright Istituto Italiano di Tecnologia (IIT), licensed under the
  Creative Commons Attribution-ShareAlike 4.0 International licence
  (CC BY-SA 4.0, https://creativecommons.org/licenses/by-sa/4.0/).
  Changes: neck and wrists welded, links on welds merged into their
  body (inertias lumped) and kept as frames, collisions replaced by
  contact spheres at the soles and thighs, gazebo and sensor tags
  removed, meshes simplified and converted from STL to OBJ,
  transmissions added. This derived model is released under the same
  licence.
-->
<robot name="icub" xmlns:drake="http://drake.mit.edu">
  <link name="root_link">
    <inertial>
      <origin xyz="0.02488209999999999 0.00010394699999999017 -0.04408060000000001" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <mass value="5.09143" />
      <inertia ixx="0.0139679" ixy="-5.93488e-06" ixz="-1.55458e-05" iyy="0.0202112" iyz="-0.00170968" izz="0.0249124" />
    </inertial>
    <visual>
      <origin xyz="-0.036399999999999995 0 0.032" rpy="1.5707963267948961 0 -1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_root_link_prt-binary.obj" />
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
        <mesh filename="meshes_body/sim_sea_2-5_r_hip_1_prt-binary.obj" />
      </geometry>
      <material name="r_hip_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="torso_1">
    <inertial>
      <origin xyz="0.027092135899999998 0.02914798 -0.00043979999999999714" rpy="0 0 0" />
      <mass value="0.67144" />
      <inertia ixx="0.00040911" ixy="-1.04522e-06" ixz="-1.02516e-06" iyy="0.000384141" iyz="6.50708e-06" izz="0.000299445" />
    </inertial>
    <visual>
      <origin xyz="0.027046299809264998 0.03199999999999968 0.036400000000000286" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_lap_belt_1_prt-binary.obj" />
      </geometry>
      <material name="torso_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_hip_1">
    <inertial>
      <origin xyz="-0.0005107999999999918 0.03809229999999998 -8.299999999999974e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.919725" />
      <inertia ixx="0.000404539" ixy="1.18502e-06" ixz="-9.64514e-07" iyy="0.000573315" iyz="-1.06028e-06" izz="0.000578982" />
    </inertial>
    <visual>
      <origin xyz="0.04285150000005946 -0.025999999999999673 0.15191299999998345" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_hip_1_prt-binary.obj" />
      </geometry>
      <material name="l_hip_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="-0.000961400405966 7.5504592792e-05 -0.0537484727039" rpy="0 0 0" />
      <mass value="0.539454" />
      <inertia ixx="0.000477694297467" ixy="7.03947634364e-08" ixz="2.90121943899e-06" iyy="0.000643085751722" iyz="1.28453040334e-06" izz="0.000334113303965" />
    </inertial>
    <visual>
      <origin xyz="0.04285149980937101 0.07010000000000424 0.15191299999996632" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_hip_2_prt-binary.obj" />
      </geometry>
      <material name="r_hip_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0427727152 0.0701138919 0.151913" rpy="1.57079632679 0 1.57079632679" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_upper_thigh_prt-binary.obj" />
      </geometry>
      <material name="r_hip_3_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="torso_2">
    <inertial>
      <origin xyz="-0.00011350780926499999 0.036152500000000004 0.05709630000000001" rpy="0 0 0" />
      <mass value="0.425685" />
      <inertia ixx="0.000829234" ixy="2.37006e-08" ixz="9.25231e-08" iyy="0.000436517" iyz="-1.74814e-07" izz="0.000604802" />
    </inertial>
    <visual>
      <origin xyz="0 0.1433 0.03865310000000001" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_lap_belt_2_prt-binary.obj" />
      </geometry>
      <material name="torso_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="-0.00107063841007 9.64910763391e-05 -0.0535229175155" rpy="0 0 0" />
      <mass value="0.542199" />
      <inertia ixx="0.000483597023552" ixy="-7.67490146074e-08" ixz="7.3452412293e-06" iyy="0.000651649989213" iyz="1.82369586585e-06" izz="0.000336837179709" />
    </inertial>
    <visual>
      <origin xyz="0.04285149980932397 -0.07010000000000878 0.15191299999997981" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_hip_2_prt-binary.obj" />
      </geometry>
      <material name="l_hip_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0428788614 -0.0700248246 0.151913" rpy="1.57079632679 0 1.57079632679" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_upper_thigh_prt-binary.obj" />
      </geometry>
      <material name="l_hip_3_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="chest">
    <inertial>
      <origin xyz="6.01897570427e-05 0.109172382992 -0.0384357778657" rpy="0 0 0" />
      <mass value="9.44779" />
      <inertia ixx="0.106414005811" ixy="0.000207839890695" ixz="0.000299615773137" iyy="0.0536125556182" iyz="-0.0127012139136" izz="0.0843074147579" />
    </inertial>
    <visual>
      <origin xyz="0 0.09280000000000001 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_chest_bb_prt-binary.obj" />
      </geometry>
      <material name="chest_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.0928 -0.024189" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_neck_1_prt-binary.obj" />
      </geometry>
      <material name="neck_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.0928 -0.024189" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_neck_2_prt-binary.obj" />
      </geometry>
      <material name="neck_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.0928 -0.024189" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_head_prt-binary.obj" />
      </geometry>
      <material name="head_color">
        <color rgba="1 1 1 1" />
      </material>
    </visual>
  </link>
  <link name="r_upper_leg">
    <inertial>
      <origin xyz="0.0033999999999999933 -2.9100000000018e-05 -0.078954" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.8035" />
      <inertia ixx="0.006477514229987116" ixy="0.0001295794295884975" ixz="5.482050947393938e-06" iyy="0.0014593786411035647" iyz="-0.0001366130868747447" izz="0.006467208238130081" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999190000003 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_thigh_prt-binary.obj" />
      </geometry>
      <material name="r_upper_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="r_thigh_0">
      <origin xyz="-0.042 -0.02 0.045" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_1">
      <origin xyz="-0.042 0.02 0.045" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_2">
      <origin xyz="-0.042 -0.02 0" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_3">
      <origin xyz="-0.042 0.02 0" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="-0.012265601413295815 3.200000000000425e-05 -0.003210642904490607" rpy="0 0 0" />
      <mass value="0.114862" />
      <inertia ixx="2.24541e-05" ixy="-1.65173e-08" ixz="-3.55626e-06" iyy="2.29582e-05" iyz="-6.13337e-08" izz="1.00116e-05" />
    </inertial>
    <visual>
      <origin xyz="0.09900792530759175 0 -0.026529248755802246" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_shoulder_1_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_shoulder_1">
    <inertial>
      <origin xyz="-0.008985000000000007 -3.300000000000525e-05 -0.0088998" rpy="0 0 0" />
      <mass value="0.114882" />
      <inertia ixx="2.24676e-05" ixy="-1.77064e-08" ixz="3.55951e-06" iyy="2.29712e-05" iyz="6.57597e-08" izz="1.00139e-05" />
    </inertial>
    <visual>
      <origin xyz="-0.12025748200000001 0 -0.032223" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_shoulder_1_prt-binary.obj" />
      </geometry>
      <material name="l_shoulder_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_upper_leg">
    <inertial>
      <origin xyz="0.0033868999999999913 0.00010179999999998524 -0.07891600000000001" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.8084" />
      <inertia ixx="0.0064851267308372795" ixy="-0.00012421121423996344" ixz="-3.973994214790893e-06" iyy="0.0014625052983306384" iyz="-0.00013681806887964204" izz="0.006476192420462333" />
    </inertial>
    <visual>
      <origin xyz="0.04370906139999997 -0.07010002459999994 0.24081299999999994" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_thigh_prt-binary.obj" />
      </geometry>
      <material name="l_upper_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="l_thigh_0">
      <origin xyz="-0.042 -0.02 0.045" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_1">
      <origin xyz="-0.042 0.02 0.045" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_2">
      <origin xyz="-0.042 -0.02 0" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_3">
      <origin xyz="-0.042 0.02 0" rpy="0 1.57079632679 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="r_lower_leg">
    <inertial>
      <origin xyz="0.0012363999999999917 -0.003513100000000033 -0.08879400000000004" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.472" />
      <inertia ixx="0.00423993167477533" ixy="0.00022881454885381036" ixz="-5.556464594531433e-05" iyy="0.0015209504344685463" iyz="-0.0002641329792432387" izz="0.004573585842061655" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999200000007 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_shank_prt-binary.obj" />
      </geometry>
      <material name="r_lower_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="-0.021414170943809915 0.00027172527255134304 -0.019440234453461297" rpy="0 0 0" />
      <mass value="0.238162" />
      <inertia ixx="0.000158626" ixy="-1.12091e-07" ixz="1.02574e-05" iyy="0.000206526" iyz="1.19785e-06" izz="0.000104956" />
    </inertial>
    <visual>
      <origin xyz="0.10658780856753214 2.3191471541783582e-07 -0.04073921211753291" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_shoulder_2_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_shoulder_2">
    <inertial>
      <origin xyz="0.021474595127247476 0.00026895789968721384 -0.019410736153453706" rpy="0 0 0" />
      <mass value="0.238162" />
      <inertia ixx="0.000159621" ixy="1.19701e-07" ixz="-1.29687e-05" iyy="0.000222574" iyz="1.20112e-06" izz="0.000120056" />
    </inertial>
    <visual>
      <origin xyz="-0.10658669158059955 1.108009343442351e-07 -0.040743380770989907" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_shoulder_2_prt-binary.obj" />
      </geometry>
      <material name="l_shoulder_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_lower_leg">
    <inertial>
      <origin xyz="0.0009997999999999951 0.0034968999999999695 -0.088567" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="1.4724" />
      <inertia ixx="0.0042369860649861665" ixy="-0.00023961518142281364" ixz="6.76166218238396e-05" iyy="0.0015222131363604985" iyz="-0.00023314283575035712" izz="0.004570071832070392" />
    </inertial>
    <visual>
      <origin xyz="0.04370906139999997 -0.07010002479999991 0.38663799999999987" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_shank_prt-binary.obj" />
      </geometry>
      <material name="l_lower_leg_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0.01514359999999999 -0.000868600000000011 4.199999999998649e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.6803" />
      <inertia ixx="0.0004046188489317631" ixy="7.498192869450776e-07" ixz="-3.013494676905822e-05" iyy="0.00044863365466369986" iyz="2.5726697409005395e-06" izz="0.00030823593913944066" />
    </inertial>
    <visual>
      <origin xyz="0.0437090152 0.07009999200000011 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_ankle_prt-binary.obj" />
      </geometry>
      <material name="r_ankle_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="r_shoulder_3">
    <inertial>
      <origin xyz="-0.0632158328557 8.2744412869e-05 0.02561368217" rpy="0 0 0" />
      <mass value="1.104234" />
      <inertia ixx="0.000715257799036" ixy="3.29446878123e-06" ixz="0.000249446646967" iyy="0.00163688875633" iyz="8.78260935562e-07" izz="0.00145834153045" />
    </inertial>
    <visual>
      <origin xyz="0.13193387916408805 0 -0.03535156676465449" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_upper_arm_prt-binary.obj" />
      </geometry>
      <material name="r_shoulder_3_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.131933879164 0 -0.0353515667647" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_elbow_prt-binary.obj" />
      </geometry>
      <material name="r_upper_arm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="l_shoulder_3">
    <inertial>
      <origin xyz="0.0633194023772 0.000122430039361 0.025613972547" rpy="0 0 0" />
      <mass value="1.105929" />
      <inertia ixx="0.000715590512711" ixy="-3.60194355486e-06" ixz="-0.000249646486134" iyy="0.00164141586116" iyz="2.42204533298e-06" izz="0.00146226773135" />
    </inertial>
    <visual>
      <origin xyz="-0.1319010376853961 0 -0.03534276691935331" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_upper_arm_prt-binary.obj" />
      </geometry>
      <material name="l_shoulder_3_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.131901037685 0 -0.0353427669194" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_elbow_prt-binary.obj" />
      </geometry>
      <material name="l_upper_arm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
  </link>
  <link name="l_ankle_1">
    <inertial>
      <origin xyz="0.015153099999999989 0.0009020000000000139 4.199999999998649e-05" rpy="1.5707963267948961 0 1.5707963267948961" />
      <mass value="0.6798" />
      <inertia ixx="0.00040447429734460005" ixy="-1.1322603878053663e-06" ixz="3.046651057758992e-05" iyy="0.0004478873540695352" iyz="2.5726583414130826e-06" izz="0.0003076030453774591" />
    </inertial>
    <visual>
      <origin xyz="0.04370906139999997 -0.07010002479999985 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_ankle_prt-binary.obj" />
      </geometry>
      <material name="l_ankle_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="r_ankle_2">
    <inertial>
      <origin xyz="0.0182530595131 -0.00317253317376 -0.0508292516806" rpy="0 0 0" />
      <mass value="0.647988" />
      <inertia ixx="0.000497050033654" ixy="-3.34440940941e-05" ixz="8.23919256204e-05" iyy="0.00173600672188" iyz="-1.7215569481e-05" izz="0.00179853870517" />
    </inertial>
    <visual>
      <origin xyz="0.043787799618642 0.07008610019070811 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_foot_prt-binary.obj" />
      </geometry>
      <material name="r_ankle_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.043709015 0.070099992 0.586938000286" rpy="1.57079632679 0 1.57079632679" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_sole_prt-binary.obj" />
      </geometry>
      <material name="r_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="r_sole_0">
      <origin xyz="-0.066 -0.0515 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_1">
      <origin xyz="-0.066 0.0435 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_2">
      <origin xyz="0.129 -0.0515 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_3">
      <origin xyz="0.129 0.0435 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="l_ankle_2">
    <inertial>
      <origin xyz="0.0182944382919 0.00317677018192 -0.0508205475906" rpy="0 0 0" />
      <mass value="0.64809" />
      <inertia ixx="0.000497184585092" ixy="3.35610412215e-05" ixz="8.26961550075e-05" iyy="0.00173948336343" iyz="1.7095033115e-05" izz="0.00180187992748" />
    </inertial>
    <visual>
      <origin xyz="0.04368169961858297 -0.07017520019076885 0.5871379999999998" rpy="1.5707963267948961 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_foot_prt-binary.obj" />
      </geometry>
      <material name="l_ankle_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0437090612 -0.0701000248 0.586938000286" rpy="1.57079632679 0 1.57079632679" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_sole_prt-binary.obj" />
      </geometry>
      <material name="l_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="l_sole_0">
      <origin xyz="-0.066 -0.0435 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_1">
      <origin xyz="-0.066 0.0515 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_2">
      <origin xyz="0.129 -0.0435 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_3">
      <origin xyz="0.129 0.0515 -0.07" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1" />
        <drake:mu_static value="1" />
        <drake:point_contact_stiffness value="100000" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="r_elbow_1">
    <inertial>
      <origin xyz="-0.091095548794 0.0185486997737 0.00915625909329" rpy="0 0 0" />
      <mass value="1.1871535" />
      <inertia ixx="0.00108310071981" ixy="-0.000309030620621" ixz="0.0015626253404" iyy="0.00696752762735" iyz="0.000134404547383" izz="0.00636054929337" />
    </inertial>
    <visual>
      <origin xyz="0.25939046331664584 0.022499899999999948 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_elbow_prosup_prt-binary.obj" />
      </geometry>
      <material name="r_elbow_1_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.258424537473 0.0224999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_forearm_prt-binary.obj" />
      </geometry>
      <material name="r_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.258424537473 0.0224999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_wrist_pitch_prt-binary.obj" />
      </geometry>
      <material name="r_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.258424537473 0.0224999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_hand_prt-binary.obj" />
      </geometry>
      <material name="r_hand_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
  </link>
  <link name="l_elbow_1">
    <inertial>
      <origin xyz="0.091040525577 0.0298717046471 0.00919213287224" rpy="0 0 0" />
      <mass value="1.1881092" />
      <inertia ixx="0.00108744336152" ixy="0.000308266041967" ixz="-0.00157026152279" iyy="0.00696789365857" iyz="0.000135474899837" izz="0.0063557723046" />
    </inertial>
    <visual>
      <origin xyz="-0.25939046331664584 0.03399989999999996 -0.08503258869619254" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_elbow_prosup_prt-binary.obj" />
      </geometry>
      <material name="l_elbow_1_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.258424537473 0.0339999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_forearm_prt-binary.obj" />
      </geometry>
      <material name="l_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.258424537473 0.0339999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_wrist_pitch_prt-binary.obj" />
      </geometry>
      <material name="l_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.258424537473 0.0339999 -0.0847737697167" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_hand_prt-binary.obj" />
      </geometry>
      <material name="l_hand_color">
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
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0.027046299999999992 0" rpy="1.5707963267948961 0 -1.5707963267948961" />
    <axis xyz="1.0 0.0 0.0" />
    <parent link="root_link" />
    <child link="torso_1" />
    <limit effort="50000" lower="-0.3490658503988659" upper="1.2217304763960306" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0.006451499999999999 -0.026000000000000023 -0.11991299999999999" rpy="0 0 -3.141592653589793" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="root_link" />
    <child link="l_hip_1" />
    <limit effort="55.5" lower="-0.7853981633974483" upper="2.3387411976724017" velocity="5.1" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 -0.04409999999999998 0" rpy="0 0 0" />
    <axis xyz="-0.9999999999999998 0.0 -2.220446049250313e-16" />
    <parent link="r_hip_1" />
    <child link="r_hip_2" />
    <limit effort="37.0" lower="-0.3490658503988659" upper="2.0943951023931953" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0.027046299809264998 0.032 -0.05734460000000001" rpy="0 0 0" />
    <axis xyz="0.0 0.0 -1.0" />
    <parent link="torso_1" />
    <child link="torso_2" />
    <limit effort="50000" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0.044099999999999986 0" rpy="0 0 0" />
    <axis xyz="0.9999999999999998 0.0 2.220446049250313e-16" />
    <parent link="l_hip_1" />
    <child link="l_hip_2" />
    <limit effort="37.0" lower="-0.3490658503988659" upper="2.0943951023931953" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0.05 0.06284210000000001" rpy="0 0 0" />
    <axis xyz="0.0 -1.0 0.0" />
    <parent link="torso_2" />
    <child link="chest" />
    <limit effort="50000" lower="-0.8726646259971648" upper="0.8726646259971648" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="-0.0009363 1.39e-05 -0.0887" rpy="0 0 0" />
    <axis xyz="0.0 -2.220446049250313e-16 -0.9999999999999998" />
    <parent link="r_hip_2" />
    <child link="r_upper_leg" />
    <limit effort="37.0" lower="-1.3962634015954636" upper="1.3962634015954636" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="-0.12001599980926501 0.09280000000000001 0.007969299999999999" rpy="0 -0.523598883792035 3.141592653589793" />
    <axis xyz="-0.965925926173269 0.0 0.25881927552505174" />
    <parent link="chest" />
    <child link="r_shoulder_1" />
    <limit effort="50000" lower="-1.6667894356545847" upper="0.17453292519943295" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0.12001600019073501 0.09280000000000001 0.007969299999999999" rpy="0 0 0" />
    <axis xyz="0.965926 0.0 0.258819" />
    <parent link="chest" />
    <child link="l_shoulder_1" />
    <limit effort="50000" lower="-1.6667894356545847" upper="0.17453292519943295" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="-0.0008302 7.52e-05 -0.0887" rpy="0 0 0" />
    <axis xyz="0.0 2.220446049250313e-16 0.9999999999999998" />
    <parent link="l_hip_2" />
    <child link="l_upper_leg" />
    <limit effort="37.0" lower="-1.3962634015954636" upper="1.3962634015954636" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.14582499999999995" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="r_upper_leg" />
    <child link="r_lower_leg" />
    <limit effort="37.0" lower="-2.1642082724729685" upper="0.06981317007977318" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="-0.007580465732273667 0 0.014210246363868029" rpy="-0.2705976115829963 -0.252680154648383 -1.5015568003498745" />
    <axis xyz="-0.258819 -2.0285226262510233e-17 -0.965926" />
    <parent link="r_shoulder_1" />
    <child link="r_shoulder_2" />
    <limit effort="50000" lower="0.0" upper="2.8064894372068823" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="-0.013671000000000016 0 0.0085204" rpy="0.2705973179159596 0.25268017754236044 -1.5015568855866173" />
    <axis xyz="-0.258819 2.0285226262510233e-17 0.965926" />
    <parent link="l_shoulder_1" />
    <child link="l_shoulder_2" />
    <limit effort="50000" lower="0.0" upper="2.8064894372068823" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.14582499999999995" rpy="0 0 0" />
    <axis xyz="-2.220446049250313e-16 -0.9999999999999998 0.0" />
    <parent link="l_upper_leg" />
    <child link="l_lower_leg" />
    <limit effort="37.0" lower="-2.1642082724729685" upper="0.06981317007977318" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.20049999999999996" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 0.9999999999999998 0.0" />
    <parent link="r_lower_leg" />
    <child link="r_ankle_1" />
    <limit effort="37.0" lower="-0.6108652381980153" upper="0.6108652381980153" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="-0.025346071323150046 2.3275042730641626e-07 -0.0053876480645656255" rpy="-0.2526895461750575 0.008518618321396994 0.06703988914196896" />
    <axis xyz="0.9659258438815126 -2.220446049250313e-16 -0.2588189794466167" />
    <parent link="r_shoulder_2" />
    <child link="r_shoulder_3" />
    <limit effort="50000" lower="-0.6457718232379019" upper="1.3962634015954636" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0.025314346831209797 1.1163643820477631e-07 -0.0054006165626487995" rpy="-0.2526895461750575 -0.008518618321396994 -0.06703988914196896" />
    <axis xyz="0.9659258438815126 2.220446049250313e-16 0.2588189794466167" />
    <parent link="l_shoulder_2" />
    <child link="l_shoulder_3" />
    <limit effort="50000" lower="-0.6457718232379019" upper="1.3962634015954636" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.20049999999999996" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 0.9999999999999998 0.0" />
    <parent link="l_lower_leg" />
    <child link="l_ankle_1" />
    <limit effort="37.0" lower="-0.6108652381980153" upper="0.6108652381980153" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="-0.9999999999999998 0.0 -2.220446049250313e-16" />
    <parent link="r_ankle_1" />
    <child link="r_ankle_2" />
    <limit effort="37.0" lower="-0.4363323129985824" upper="0.4363323129985824" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0" />
    <axis xyz="0.9999999999999998 0.0 2.220446049250313e-16" />
    <parent link="l_ankle_1" />
    <child link="l_ankle_2" />
    <limit effort="37.0" lower="-0.4363323129985824" upper="0.4363323129985824" velocity="7.64" />
    <dynamics damping="0.223" friction="0.0" />
  </joint>
  <joint name="r_elbow" type="revolute">
    <origin xyz="-0.127456584153 -0.0224999 0.0496810219315" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 1.0000000000000002 0.0" />
    <parent link="r_shoulder_3" />
    <child link="r_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0.127489425631 -0.0339999 0.0496898217768" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 -1.0000000000000002 0.0" />
    <parent link="l_shoulder_3" />
    <child link="l_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <frame name="root_link_ems_gyro_eb5" link="root_link" xyz="0.0493308 -0.0125771 -0.115691" rpy="3.14159265359 1.29154404503 3.14159265359" />
  <frame name="base_link" link="root_link" xyz="0 0 0" rpy="0 0 0" />
  <frame name="r_upper_leg_ft_gyro_3b11" link="r_hip_2" xyz="0.0065638 -0.0085861 -0.059282" rpy="0 0 1.57079632679" />
  <frame name="r_hip_3" link="r_hip_2" xyz="-0.0009363 1.39e-05 -0.0743" rpy="3.14159265359 0 0" />
  <frame name="l_upper_leg_ft_gyro_3b12" link="l_hip_2" xyz="0.00667 -0.0085248 -0.059282" rpy="0 0 1.57079632679" />
  <frame name="l_hip_3" link="l_hip_2" xyz="-0.0008302 7.52e-05 -0.0743" rpy="3.14159265359 0 0" />
  <frame name="r_leg_ft" link="r_hip_2" xyz="-0.0009363 1.39e-05 -0.0743" rpy="3.14159265359 0 0" />
  <frame name="chest_ems_gyro_eb1" link="chest" xyz="0.0692016001907 0.064548 -0.0635258" rpy="3.1415169123 -0.261799309122 0.000292641880255" />
  <frame name="chest_ems_gyro_eb2" link="chest" xyz="0.0160371001907 0.087559 -0.0653479" rpy="3.14159050104 0.261799319819 3.14158433678" />
  <frame name="chest_ems_gyro_eb3" link="chest" xyz="-0.0186416998093 0.064521 -0.0770785" rpy="3.14110916203 0.261100516471 -0.000309071462556" />
  <frame name="chest_ems_gyro_eb4" link="chest" xyz="-0.0665783998093 0.087559 -0.0518054" rpy="-3.14159050476 -0.261799319819 3.14158433987" />
  <frame name="neck_1" link="chest" xyz="-0.0142999998093 0.172797 0.0053118" rpy="0 0 0" />
  <frame name="l_leg_ft" link="l_hip_2" xyz="-0.0008302 7.52e-05 -0.0743" rpy="3.14159265359 0 0" />
  <frame name="r_upper_leg_ems_gyro_eb8" link="r_upper_leg" xyz="-0.013079 0.0404071 -0.035655" rpy="1.37340076695 1.57079632679 -0.19739555985" />
  <frame name="r_upper_leg_ems_gyro_eb11" link="r_upper_leg" xyz="-0.013081 -0.0404069 -0.087979" rpy="1.37340076695 1.57079632679 -0.19739555985" />
  <frame name="r_upper_leg_back_contact" link="r_upper_leg" xyz="-0.0511998 0 0.0146" rpy="0 1.57079632679 0" />
  <frame name="r_upper_leg_dh_frame" link="r_upper_leg" xyz="0 0 -0.145825" rpy="1.57079632679 0 0" />
  <frame name="neck_2" link="chest" xyz="0 0.182297 0.02611177" rpy="0 0 0" />
  <frame name="l_upper_leg_ems_gyro_eb6" link="l_upper_leg" xyz="-0.013081 -0.0404072 -0.087979" rpy="1.37340076695 1.57079632679 -0.19739555985" />
  <frame name="l_upper_leg_ems_gyro_eb10" link="l_upper_leg" xyz="-0.013079 0.0404068 -0.035655" rpy="-1.57079632679 -1.57079632679 0" />
  <frame name="l_upper_leg_back_contact" link="l_upper_leg" xyz="-0.0512567 0 0.0146" rpy="0 1.57079632679 0" />
  <frame name="l_upper_leg_dh_frame" link="l_upper_leg" xyz="0 0 -0.145825" rpy="1.57079632679 0 0" />
  <frame name="r_lower_leg_ems_gyro_eb9" link="r_lower_leg" xyz="0.044503308 0.0143435 -0.088301" rpy="-3.14159265359 -1.35262978345 0" />
  <frame name="r_lower_leg_skin_0" link="r_lower_leg" xyz="0.0544117 -0.0312149 -0.002634" rpy="2.0917380914e-06 -1.41530676247 2.48648458622" />
  <frame name="r_lower_leg_skin_3" link="r_lower_leg" xyz="0.05157879 0.0304205 -0.002843" rpy="0 -1.42951054083 -2.30391484186" />
  <frame name="r_lower_leg_skin_4" link="r_lower_leg" xyz="0.0583103 0.0167836 0.007272" rpy="-2.98636361418e-07 -1.25636748876 -2.75892380087" />
  <frame name="r_lower_leg_skin_5" link="r_lower_leg" xyz="0.0636504 0.0003094 -0.001972" rpy="0 -1.38652215068 -3.14147169807" />
  <frame name="r_lower_leg_skin_6" link="r_lower_leg" xyz="0.05208554 0.0304434 -0.022149" rpy="-3.14158927953 -1.46785123411 0.837492889077" />
  <frame name="r_lower_leg_skin_9" link="r_lower_leg" xyz="0.0598214 0.0167972 -0.030962" rpy="-3.14159202356 -1.34224755325 0.379294477718" />
  <frame name="r_lower_leg_skin_10" link="r_lower_leg" xyz="0.0644607 0.0003424 -0.021205" rpy="3.14159265355 -1.47095803541 0.000430021675261" />
  <frame name="r_lower_leg_skin_11" link="r_lower_leg" xyz="0.0607108 -0.0160916 -0.030885" rpy="-3.14159218252 -1.3281180406 -0.27213836788" />
  <frame name="r_lower_leg_skin_14" link="r_lower_leg" xyz="0.0550477 -0.0311759 -0.0219" rpy="-3.14159181885 -1.46502735635 -0.654033407167" />
  <frame name="r_lower_leg_skin_15" link="r_lower_leg" xyz="0.0591708 -0.0161788 0.007243" rpy="4.27484256882e-07 -1.25203633076 2.86798859471" />
  <frame name="r_lower_leg_skin_16" link="r_lower_leg" xyz="0.0272876 -0.0502869 -0.004549" rpy="1.33075915162e-05 -1.53260853515 1.96280242835" />
  <frame name="r_lower_leg_skin_17" link="r_lower_leg" xyz="0.027875 -0.0503119 -0.023882" rpy="-3.1415645262 -1.56366240237 -1.18022508756" />
  <frame name="r_lower_leg_skin_19" link="r_lower_leg" xyz="0.03575341 0.0410628 0.006065" rpy="-8.90877718263e-07 -1.43498696978 -2.15863618017" />
  <frame name="r_lower_leg_skin_20" link="r_lower_leg" xyz="0.0234419 0.0479908 -0.004952" rpy="-3.2055654956e-06 -1.50015513031 -1.86755092413" />
  <frame name="r_lower_leg_skin_21" link="r_lower_leg" xyz="0.0242704 0.0485378 -0.024277" rpy="2.29671149568e-05 -1.55545513881 -1.87411972316" />
  <frame name="r_lower_leg_skin_28" link="r_lower_leg" xyz="0.04087216 -0.0424399 -0.032756" rpy="3.14158088865 -1.52252462169 -0.929681029763" />
  <frame name="r_lower_leg_skin_29" link="r_lower_leg" xyz="0.03846638 -0.0435159 -0.05242" rpy="3.14158017044 -1.53429841563 -0.915436346631" />
  <frame name="r_lower_leg_skin_31" link="r_lower_leg" xyz="0.0391464 -0.0422709 0.006327" rpy="-6.58381747121e-07 -1.4186494462 2.20853032986" />
  <frame name="r_lower_leg_skin_32" link="r_lower_leg" xyz="0.04598303 0.0325847 -0.080733" rpy="-3.14159014988 -1.52238289798 0.645940380887" />
  <frame name="r_lower_leg_skin_35" link="r_lower_leg" xyz="0.04774868 -0.0312319 -0.080113" rpy="-3.14158668275 -1.51758467332 -0.541532486468" />
  <frame name="r_lower_leg_skin_36" link="r_lower_leg" xyz="0.0532241 -0.0156018 -0.088362" rpy="-3.14159034144 -1.51587265281 -0.20740733566" />
  <frame name="r_lower_leg_skin_37" link="r_lower_leg" xyz="0.0552572 0.0009644 -0.078318" rpy="-3.14158180452 -1.52318336898 0.00752450583063" />
  <frame name="r_lower_leg_skin_38" link="r_lower_leg" xyz="0.04880469 -0.0312629 -0.060757" rpy="3.14158665199 -1.5157299554 -0.54215359959" />
  <frame name="r_lower_leg_skin_41" link="r_lower_leg" xyz="0.0566009 -0.0159129 -0.049854" rpy="-3.14159198825 -1.40681343597 -0.248233089413" />
  <frame name="r_lower_leg_skin_42" link="r_lower_leg" xyz="0.0570106 0.0007962 -0.05908" rpy="3.14158970239 -1.43524750416 0.00687943651504" />
  <frame name="r_lower_leg_skin_43" link="r_lower_leg" xyz="0.04712544 0.0323653 -0.061362" rpy="-3.14159136621 -1.53843038237 0.624217523667" />
  <frame name="r_lower_leg_skin_46" link="r_lower_leg" xyz="0.0558157 0.0172164 -0.05018" rpy="-3.14158987809 -1.42759881603 0.325607710876" />
  <frame name="r_lower_leg_skin_47" link="r_lower_leg" xyz="0.05264165 0.0176388 -0.08886" rpy="3.14158963519 -1.51690559406 0.262640425058" />
  <frame name="r_lower_leg_skin_49" link="r_lower_leg" xyz="0.04113139 0.0324385 -0.138859" rpy="-3.14158934751 -1.48996135695 0.729763592113" />
  <frame name="r_lower_leg_skin_50" link="r_lower_leg" xyz="0.043016963 0.0325273 -0.119469" rpy="3.14159069596 -1.49900732636 0.695784020081" />
  <frame name="r_lower_leg_skin_51" link="r_lower_leg" xyz="0.05141584 0.017759 -0.108206" rpy="-3.14158890179 -1.50628475717 0.272079935713" />
  <frame name="r_lower_leg_skin_52" link="r_lower_leg" xyz="0.05299834 0.0012664 -0.116895" rpy="-3.14159164042 -1.50318674421 0.0108717260994" />
  <frame name="r_lower_leg_skin_53" link="r_lower_leg" xyz="0.05207314 -0.0154339 -0.107654" rpy="3.14159063987 -1.50595307447 -0.211407322892" />
  <frame name="r_lower_leg_skin_54" link="r_lower_leg" xyz="0.0451271 -0.0307489 -0.118787" rpy="3.14158825193 -1.49745145571 -0.575115374473" />
  <frame name="r_lower_leg_skin_55" link="r_lower_leg" xyz="0.043502679 -0.0304889 -0.138143" rpy="3.14158906486 -1.48995787038 -0.597219943789" />
  <frame name="r_lower_leg_skin_56" link="r_lower_leg" xyz="0.04926841 -0.015121 -0.146218" rpy="-3.14158920404 -1.49124819828 -0.2234844764" />
  <frame name="r_lower_leg_skin_60" link="r_lower_leg" xyz="0.04836968 0.018056 -0.146938" rpy="-3.14159173337 -1.48985968527 0.302951871954" />
  <frame name="r_lower_leg_skin_61" link="r_lower_leg" xyz="0.05161954 0.0014266 -0.136169" rpy="-3.14159100925 -1.49602097086 0.0132014275205" />
  <frame name="head" link="chest" xyz="0 0.159953 0.0053118" rpy="0 0 0" />
  <frame name="l_lower_leg_ems_gyro_eb7" link="l_lower_leg" xyz="0.044503354 0.0118185 -0.088301" rpy="-3.14159265359 -1.35262978345 0" />
  <frame name="imu_frame" link="chest" xyz="0.00950000019074 0.293397 0.0146118" rpy="-1.42889927219 1.57079632679 0.141897054604" />
  <frame name="head_imu_0" link="chest" xyz="0.00950000019074 0.293397 0.0146118" rpy="-1.42889927219 1.57079632679 0.141897054604" />
  <frame name="r_arm_ft" link="r_shoulder_3" xyz="-0.0508973017665 0 0.0291670296206" rpy="0 -1.30899700697 0" />
  <frame name="r_arm_ft_imu" link="r_shoulder_3" xyz="-0.0508973017665 0 0.0291670296206" rpy="0 -1.30899700697 0" />
  <frame name="r_upper_arm" link="r_shoulder_3" xyz="-0.0508973017665 0 0.0291670296206" rpy="0 -1.30899700697 0" />
  <frame name="l_arm_ft" link="l_shoulder_3" xyz="0.0509301432452 0 0.0291758294659" rpy="0 -1.30899700697 3.14159265359" />
  <frame name="l_arm_ft_imu" link="l_shoulder_3" xyz="0.0509301432452 0 0.0291758294659" rpy="0 -1.30899700697 3.14159265359" />
  <frame name="l_upper_arm" link="l_shoulder_3" xyz="0.0509301432452 0 0.0291758294659" rpy="0 -1.30899700697 3.14159265359" />
  <frame name="r_foot_ft_gyro_3b14" link="r_ankle_2" xyz="0.0040001 -0.0086 -0.045282" rpy="0 0 1.57079632679" />
  <frame name="r_foot" link="r_ankle_2" xyz="-0.0035 0 -0.0605" rpy="3.14159265359 0 0" />
  <frame name="l_foot_ft_gyro_3b13" link="l_ankle_2" xyz="0.0040002 -0.0086 -0.045282" rpy="0 0 1.57079632679" />
  <frame name="l_foot" link="l_ankle_2" xyz="-0.0035 0 -0.0605" rpy="3.14159265359 0 0" />
  <frame name="r_foot_ft" link="r_ankle_2" xyz="-0.0035 0 -0.0605" rpy="3.14159265359 0 0" />
  <frame name="r_sole" link="r_ankle_2" xyz="0 0 -0.0645" rpy="0 0 0" />
  <frame name="r_sole_skin_0" link="r_ankle_2" xyz="0.1121 0.0075 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_1" link="r_ankle_2" xyz="0.0977424 -0.0054276 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_2" link="r_ankle_2" xyz="0.1017593 -0.0243254 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_3" link="r_ankle_2" xyz="0.0874017 -0.0372529 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_4" link="r_ankle_2" xyz="0.0690273 -0.0312829 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_8" link="r_ankle_2" xyz="0.04663604 -0.0064148 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_9" link="r_ankle_2" xyz="0.04261919 0.012483 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_10" link="r_ankle_2" xyz="0.0569767 0.0254106 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_11" link="r_ankle_2" xyz="0.0753512 0.0194404 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_12" link="r_ankle_2" xyz="0.079368 0.0005426 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_13" link="r_ankle_2" xyz="0.0650105 -0.012385 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_14" link="r_ankle_2" xyz="0.0897087 0.032368 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_15" link="r_ankle_2" xyz="0.1080831 0.0263978 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_17" link="r_ankle_2" xyz="-0.0331855 -0.0332569 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_18" link="r_ankle_2" xyz="-0.0515599 -0.027287 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_19" link="r_ankle_2" xyz="-0.0555767 -0.0083892 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_20" link="r_ankle_2" xyz="-0.0412192 0.0045384 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_21" link="r_ankle_2" xyz="0.0322785 -0.0193424 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_22" link="r_ankle_2" xyz="0.0242448 0.0184532 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_24" link="r_ankle_2" xyz="-0.0084872 0.0114958 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_25" link="r_ankle_2" xyz="0.0098872 0.0055256 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_26" link="r_ankle_2" xyz="0.0139041 -0.0133722 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_27" link="r_ankle_2" xyz="-0.0004535 -0.0262998 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_28" link="r_ankle_2" xyz="-0.0188279 -0.0203296 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_sole_skin_29" link="r_ankle_2" xyz="-0.0228448 -0.0014318 -0.068" rpy="3.14159265359 0 0" />
  <frame name="r_foot_dh_frame" link="r_ankle_2" xyz="-0.0035 0 -0.0645" rpy="3.33399974295e-11 -1.57079265359 3.14159265356" />
  <frame name="r_forearm" link="r_elbow_1" xyz="-0.0384624299027 0.0224999 -0.00522316819403" rpy="0 0 0" />
  <frame name="l_forearm" link="l_elbow_1" xyz="0.0384624299027 0.0339999 -0.00522316819403" rpy="0 0 0" />
  <frame name="l_foot_ft" link="l_ankle_2" xyz="-0.0035 0 -0.0605" rpy="3.14159265359 0 0" />
  <frame name="l_sole" link="l_ankle_2" xyz="0 0 -0.0645" rpy="0 0 0" />
  <frame name="l_sole_skin_0" link="l_ankle_2" xyz="0.04663609 0.0064148 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_1" link="l_ankle_2" xyz="0.0650105 0.0123855 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_2" link="l_ankle_2" xyz="0.0690274 0.0312828 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_3" link="l_ankle_2" xyz="0.0874018 0.0372538 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_4" link="l_ankle_2" xyz="0.1017593 0.0243254 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_8" link="l_ankle_2" xyz="0.1121 -0.0074995 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_9" link="l_ankle_2" xyz="0.1080832 -0.0263973 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_10" link="l_ankle_2" xyz="0.0897088 -0.032368 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_11" link="l_ankle_2" xyz="0.0753512 -0.0194399 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_12" link="l_ankle_2" xyz="0.0793681 -0.0005426 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_13" link="l_ankle_2" xyz="0.0977425 0.0054281 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_14" link="l_ankle_2" xyz="0.0569768 -0.0254106 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_15" link="l_ankle_2" xyz="0.04261923 -0.0124825 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_17" link="l_ankle_2" xyz="-0.0412191 -0.0045385 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_18" link="l_ankle_2" xyz="-0.0555767 0.0083897 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_19" link="l_ankle_2" xyz="-0.0515598 0.027287 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_20" link="l_ankle_2" xyz="-0.0331854 0.0332578 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_21" link="l_ankle_2" xyz="0.0242448 -0.0184533 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_22" link="l_ankle_2" xyz="0.0322785 0.0193429 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_24" link="l_ankle_2" xyz="-0.0004534 0.0263003 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_25" link="l_ankle_2" xyz="0.0139041 0.0133722 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_26" link="l_ankle_2" xyz="0.0098873 -0.0055251 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_27" link="l_ankle_2" xyz="-0.0084871 -0.0114959 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_28" link="l_ankle_2" xyz="-0.0228447 0.0014323 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_sole_skin_29" link="l_ankle_2" xyz="-0.0188279 0.0203296 -0.068" rpy="3.14159265359 0 0" />
  <frame name="l_foot_dh_frame" link="l_ankle_2" xyz="-0.0035 0 -0.0645" rpy="3.33399974295e-11 -1.57079265359 3.14159265356" />
  <frame name="r_forearm_skin_0" link="r_elbow_1" xyz="-0.0839117585645 0.0525769 -0.011509728573" rpy="1.69181522292 -0.271026744341 -3.06880438227" />
  <frame name="r_forearm_skin_1" link="r_elbow_1" xyz="-0.0718353234852 0.0513259 -0.0250688549651" rpy="1.86694023278 -0.274442533764 -3.09946977984" />
  <frame name="r_forearm_skin_2" link="r_elbow_1" xyz="-0.0531613228879 0.0537789 -0.0212349020311" rpy="1.72847287019 -0.264015219116 -3.12733260687" />
  <frame name="r_forearm_skin_3" link="r_elbow_1" xyz="-0.0840297235247 -0.0083911 -0.0115531774875" rpy="-1.69487280859 -0.269757727104 3.07959743574" />
  <frame name="r_forearm_skin_4" link="r_elbow_1" xyz="-0.101995063202 -0.0056164 -0.0142210107747" rpy="-1.80734960194 -0.0393131796327 2.97997643632" />
  <frame name="r_forearm_skin_5" link="r_elbow_1" xyz="-0.107283624099 0.0045516 -0.0283365043731" rpy="-2.5410475806 -0.385627260642 3.05486989667" />
  <frame name="r_forearm_skin_6" link="r_elbow_1" xyz="-0.0718572735281 -0.007048 -0.0250557265373" rpy="-1.86628164653 -0.272886336181 3.10448585021" />
  <frame name="r_forearm_skin_7" link="r_elbow_1" xyz="-0.0531848559101 -0.0094423 -0.0211558164644" rpy="-1.72564640857 -0.263992900722 3.12721254266" />
  <frame name="r_forearm_skin_8" link="r_elbow_1" xyz="-0.0613152927581 0.0127137 -0.047108314569" rpy="-2.94801979137 -0.270605090512 3.13980557285" />
  <frame name="r_forearm_skin_9" link="r_elbow_1" xyz="-0.0760657033709 0.0035449 -0.0392395053127" rpy="-2.58406517708 -0.2933217196 3.12128407396" />
  <frame name="r_forearm_skin_10" link="r_elbow_1" xyz="-0.0926909509914 0.0127138 -0.0373700764806" rpy="-2.94123313406 -0.328304471922 3.1276263754" />
  <frame name="r_forearm_skin_11" link="r_elbow_1" xyz="-0.092686521105 0.0315429 -0.0373662941392" rpy="2.93929835957 -0.329101389745 -3.12731916446" />
  <frame name="r_forearm_skin_12" link="r_elbow_1" xyz="-0.0760618932895 0.0407159 -0.0392422861901" rpy="2.58303505964 -0.29483050207 -3.12026580314" />
  <frame name="r_forearm_skin_13" link="r_elbow_1" xyz="-0.0613175167432 0.0315479 -0.0471150691149" rpy="2.94896679198 -0.270583947189 -3.13981880352" />
  <frame name="r_forearm_skin_14" link="r_elbow_1" xyz="-0.107232757539 0.0396599 -0.0282471240451" rpy="2.48044991868 -0.295542566281 -2.91877349139" />
  <frame name="r_forearm_skin_15" link="r_elbow_1" xyz="-0.101841071869 0.0496449 -0.0140172227495" rpy="1.80492769741 -0.289783281916 -3.02765891428" />
  <frame name="r_forearm_skin_16" link="r_elbow_1" xyz="-0.0763872517726 0.0529869 0.0154137821664" rpy="1.41280007026 -0.25082462139 -3.06572742343" />
  <frame name="r_forearm_skin_17" link="r_elbow_1" xyz="-0.0927794847848 0.0502249 0.0251059558238" rpy="1.27223716205 -0.23059304703 -3.03195542837" />
  <frame name="r_forearm_skin_19" link="r_elbow_1" xyz="-0.0765890406164 -0.0087942 0.015467437199" rpy="-1.41560888703 -0.252569290226 3.07715217889" />
  <frame name="r_forearm_skin_22" link="r_elbow_1" xyz="-0.0928798249448 -0.0062224 0.0253805834668" rpy="-1.2658242728 -0.234328151379 3.04788317971" />
  <frame name="r_forearm_skin_24" link="r_elbow_1" xyz="-0.108496961859 0.0127835 0.04484594052" rpy="-0.23489327644 -0.0388172993982 3.08676345459" />
  <frame name="r_forearm_skin_25" link="r_elbow_1" xyz="-0.0920623515322 0.0042761 0.0402466443105" rpy="-0.564295527715 -0.136980272197 3.05963182792" />
  <frame name="r_forearm_skin_28" link="r_elbow_1" xyz="-0.0920483571174 0.0399119 0.0401288692029" rpy="0.59077064408 -0.0531607226063 3.10597081167" />
  <frame name="r_forearm_skin_29" link="r_elbow_1" xyz="-0.108498010406 0.0314539 0.0447879354293" rpy="0.248630982209 -0.0383136556786 -3.08328999116" />
  <frame name="r_forearm_dh_frame" link="r_elbow_1" xyz="-0.141333532276 0.0225069 0.022341053117" rpy="-0.261799319827 0 -1.57079632679" />
  <frame name="r_wrist_1" link="r_elbow_1" xyz="-0.141967638776 0.0225069 0.0199745347995" rpy="0 0 0" />
  <frame name="l_forearm_skin_0" link="l_elbow_1" xyz="0.0839117585645 0.001683 -0.011509728573" rpy="1.69181522292 -0.271026744341 0.0727882713185" />
  <frame name="l_forearm_skin_1" link="l_elbow_1" xyz="0.0718353234852 0.0029337 -0.0250688549651" rpy="1.86694023278 -0.274442533764 0.0421228737473" />
  <frame name="l_forearm_skin_2" link="l_elbow_1" xyz="0.0531613228879 0.0004815 -0.0212349020311" rpy="1.72847287019 -0.264015219116 0.0142600467197" />
  <frame name="l_forearm_skin_3" link="l_elbow_1" xyz="0.0840297235247 0.0626509 -0.0115531774875" rpy="-1.69487280859 -0.269757727104 -0.061995217851" />
  <frame name="l_forearm_skin_4" link="l_elbow_1" xyz="0.101995063202 0.0598769 -0.0142210107747" rpy="-1.81747870108 -0.287406884885 -0.0998316152826" />
  <frame name="l_forearm_skin_5" link="l_elbow_1" xyz="0.107283624099 0.0497089 -0.0283365043731" rpy="-2.5410475806 -0.385627260642 -0.0867227569203" />
  <frame name="l_forearm_skin_6" link="l_elbow_1" xyz="0.0718572735281 0.0613079 -0.0250557265373" rpy="-1.86628164653 -0.272886336181 -0.0371068033783" />
  <frame name="l_forearm_skin_7" link="l_elbow_1" xyz="0.0531848559101 0.0637019 -0.0211558164644" rpy="-1.72564640857 -0.263992900722 -0.0143801109253" />
  <frame name="l_forearm_skin_8" link="l_elbow_1" xyz="0.0613152927581 0.0415459 -0.047108314569" rpy="-2.94801979137 -0.270605090512 -0.00178708074348" />
  <frame name="l_forearm_skin_9" link="l_elbow_1" xyz="0.0760657033709 0.0507149 -0.0392395053127" rpy="-2.58406517708 -0.2933217196 -0.0203085796276" />
  <frame name="l_forearm_skin_10" link="l_elbow_1" xyz="0.0926909509914 0.0415459 -0.0373700764806" rpy="-2.94123313406 -0.328304471922 -0.0139662781936" />
  <frame name="l_forearm_skin_11" link="l_elbow_1" xyz="0.092686521105 0.0227167 -0.0373662941392" rpy="2.93929835957 -0.329101389745 0.0142734891292" />
  <frame name="l_forearm_skin_12" link="l_elbow_1" xyz="0.0760618932895 0.0135443 -0.0392422861901" rpy="2.58303505964 -0.29483050207 0.021326850448" />
  <frame name="l_forearm_skin_13" link="l_elbow_1" xyz="0.0613175167432 0.0227121 -0.0471150691149" rpy="2.94896679198 -0.270583947189 0.00177385006765" />
  <frame name="l_forearm_skin_14" link="l_elbow_1" xyz="0.107232757539 0.0146 -0.0282471240451" rpy="2.52462250363 -0.387794511771 0.0912924111683" />
  <frame name="l_forearm_skin_15" link="l_elbow_1" xyz="0.101841071869 0.0046156 -0.0140172227495" rpy="1.80492769741 -0.289783281916 0.113933739306" />
  <frame name="l_forearm_skin_16" link="l_elbow_1" xyz="0.0763872517726 0.0012731 0.0154137821664" rpy="1.41280007026 -0.25082462139 0.0758652301584" />
  <frame name="l_forearm_skin_17" link="l_elbow_1" xyz="0.0927794847848 0.0040353 0.0251059558238" rpy="1.27223716205 -0.23059304703 0.109637225219" />
  <frame name="l_forearm_skin_19" link="l_elbow_1" xyz="0.0765890406164 0.0630539 0.015467437199" rpy="-1.41560888703 -0.252569290226 -0.0644404747027" />
  <frame name="l_forearm_skin_22" link="l_elbow_1" xyz="0.0928798249448 0.0604829 0.0253805834668" rpy="-1.2658242728 -0.234328151379 -0.0937094738802" />
  <frame name="l_forearm_skin_24" link="l_elbow_1" xyz="0.108496961859 0.0414769 0.04484594052" rpy="-0.23489327644 -0.0388172993982 -0.0548291989999" />
  <frame name="l_forearm_skin_25" link="l_elbow_1" xyz="0.0920623515322 0.0499839 0.0402466443105" rpy="-0.564295527715 -0.136980272197 -0.0819608256656" />
  <frame name="l_forearm_skin_28" link="l_elbow_1" xyz="0.0920483571174 0.0143477 0.0401288692029" rpy="0.579311106949 -0.133994306778 0.0867597858312" />
  <frame name="l_forearm_skin_29" link="l_elbow_1" xyz="0.108498010406 0.0228063 0.0447879354293" rpy="0.248630982209 -0.0383136556786 0.0583026624266" />
  <frame name="l_forearm_dh_frame" link="l_elbow_1" xyz="0.141333532276 0.0340069 0.022341053117" rpy="2.87979333376 0 1.57079632679" />
  <frame name="l_wrist_1" link="l_elbow_1" xyz="0.141889993082 0.0340069 0.0202643125527" rpy="0 0 0" />
  <frame name="r_hand" link="r_elbow_1" xyz="-0.141333532276 0.003007 0.022341053117" rpy="0 0 0" />
  <frame name="l_hand" link="l_elbow_1" xyz="0.141255886582 0.014507 0.0226308308702" rpy="0 0 0" />
  <frame name="r_hand_dh_frame" link="r_elbow_1" xyz="-0.198987830119 -0.0025498 0.0360348854254" rpy="-1.57079632679 -0.261799319827 3.14159265359" />
  <frame name="l_hand_dh_frame" link="l_elbow_1" xyz="0.198910184425 0.0089502 0.0363246631785" rpy="-1.57079632679 -0.261799319827 0" />
  <frame name="l_sole_contact" link="l_ankle_2" xyz="0 0 -0.075" rpy="0 0 0" />
  <frame name="r_sole_contact" link="r_ankle_2" xyz="0 0 -0.075" rpy="0 0 0" />
  <frame name="l_upper_leg_contact" link="l_upper_leg" xyz="-0.052 0 0" rpy="0 1.57079632679 0" />
  <frame name="r_upper_leg_contact" link="r_upper_leg" xyz="-0.052 0 0" rpy="0 1.57079632679 0" />
  <transmission name="torso_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="torso_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="torso_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="torso_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="torso_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="torso_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="torso_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="torso_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="torso_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_shoulder_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_shoulder_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_shoulder_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_shoulder_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_shoulder_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_shoulder_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_shoulder_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_shoulder_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_shoulder_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_elbow_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_elbow">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_elbow_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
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
  <transmission name="l_hip_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_hip_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_hip_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_hip_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_hip_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_hip_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_hip_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_hip_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_hip_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_knee">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_knee_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_ankle_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_ankle_pitch">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_ankle_pitch_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="l_ankle_roll_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="l_ankle_roll">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="l_ankle_roll_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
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
