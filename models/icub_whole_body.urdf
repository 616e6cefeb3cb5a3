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
      <origin xyz="-0.0009614004059660335 7.550459279195063e-05 -0.05374847270388204" rpy="0 0 0" />
      <mass value="0.539454" />
      <inertia ixx="0.000477694297466898" ixy="7.039476343635766e-08" ixz="2.9012194389913596e-06" iyy="0.0006430857517217771" iyz="1.2845304033379738e-06" izz="0.00033411330396519164" />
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
      <origin xyz="0.042772715200000005 0.07011389189999992 0.1519129999999665" rpy="1.570796326794897 0 1.5707963267948961" />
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
      <origin xyz="-0.0010706384100671502 9.64910763391381e-05 -0.053522917515524696" rpy="0 0 0" />
      <mass value="0.542199" />
      <inertia ixx="0.00048359702355210287" ixy="-7.674901460735155e-08" ixz="7.345241229301313e-06" iyy="0.0006516499892126947" iyz="1.823695865850448e-06" izz="0.0003368371797092012" />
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
      <origin xyz="0.042878861399999975 -0.07002482460000001 0.1519129999999807" rpy="1.570796326794897 0 1.5707963267948961" />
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
      <origin xyz="6.018975704267619e-05 0.10917238299178961 -0.03843577786569134" rpy="0 0 0" />
      <mass value="9.44779" />
      <inertia ixx="0.10641400581100514" ixy="0.00020783989069487937" ixz="0.0002996157731373087" iyy="0.05361255561815647" iyz="-0.012701213913567464" izz="0.08430741475786939" />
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
      <origin xyz="0 0.0928 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_neck_1_prt-binary.obj" />
      </geometry>
      <material name="neck_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.0928 -0.024189000000000002" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_neck_2_prt-binary.obj" />
      </geometry>
      <material name="neck_2_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.0928 -0.024189000000000002" rpy="0 0 0" />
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
      <origin xyz="-0.041999999999999996 -0.02 0.045" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_1">
      <origin xyz="-0.041999999999999996 0.02 0.045" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_2">
      <origin xyz="-0.041999999999999996 -0.02 0" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_thigh_3">
      <origin xyz="-0.041999999999999996 0.02 0" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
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
      <origin xyz="-0.041999999999999996 -0.02 0.045" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_1">
      <origin xyz="-0.041999999999999996 0.02 0.045" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_2">
      <origin xyz="-0.041999999999999996 -0.02 0" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_thigh_3">
      <origin xyz="-0.041999999999999996 0.02 0" rpy="0 1.5707963267948966 0" />
      <geometry>
        <sphere radius="0.01" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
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
      <origin xyz="-0.06321583285574602 8.274441286901895e-05 0.02561368217001042" rpy="0 0 0" />
      <mass value="1.104234" />
      <inertia ixx="0.0007152577990362781" ixy="3.2944687812276686e-06" ixz="0.0002494466469668075" iyy="0.0016368887563298416" iyz="8.782609355623087e-07" izz="0.0014583415304498888" />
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
      <origin xyz="0.13193387916408794 0 -0.03535156676465455" rpy="0 0 0" />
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
      <origin xyz="0.06331940237722168 0.00012243003936056258 0.025613972547014714" rpy="0 0 0" />
      <mass value="1.105929" />
      <inertia ixx="0.0007155905127107706" ixy="-3.6019435548587444e-06" ixz="-0.000249646486134019" iyy="0.0016414158611641283" iyz="2.422045332984618e-06" izz="0.0014622677313491724" />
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
      <origin xyz="-0.13190103768539596 0 -0.03534276691935341" rpy="0 0 0" />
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
      <origin xyz="0.018253059513139124 -0.003172533173762479 -0.05082925168058673" rpy="0 0 0" />
      <mass value="0.647988" />
      <inertia ixx="0.0004970500336535496" ixy="-3.344409409414466e-05" ixz="8.23919256203849e-05" iyy="0.0017360067218810497" iyz="-1.7215569481037217e-05" izz="0.0017985387051676926" />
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
      <origin xyz="0.043709015000000004 0.07009999199999993 0.5869380002860779" rpy="1.570796326794897 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_sole_prt-binary.obj" />
      </geometry>
      <material name="r_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="r_sole_0">
      <origin xyz="-0.066 -0.0515 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_1">
      <origin xyz="-0.066 0.0435 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_2">
      <origin xyz="0.129 -0.0515 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="r_sole_3">
      <origin xyz="0.129 0.0435 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="l_ankle_2">
    <inertial>
      <origin xyz="0.01829443829190389 0.003176770181919168 -0.05082054759061244" rpy="0 0 0" />
      <mass value="0.64809" />
      <inertia ixx="0.0004971845850918455" ixy="3.3561041221453706e-05" ixz="8.269615500751162e-05" iyy="0.0017394833634275558" iyz="1.709503311499172e-05" izz="0.001801879927476451" />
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
      <origin xyz="0.04370906119999997 -0.07010002480000005 0.5869380002860819" rpy="1.570796326794897 0 1.5707963267948961" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_sole_prt-binary.obj" />
      </geometry>
      <material name="l_foot_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <collision name="l_sole_0">
      <origin xyz="-0.066 -0.0435 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_1">
      <origin xyz="-0.066 0.0515 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_2">
      <origin xyz="0.129 -0.0435 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
    <collision name="l_sole_3">
      <origin xyz="0.129 0.0515 -0.06999999999999999" rpy="0 0 0" />
      <geometry>
        <sphere radius="0.005" />
      </geometry>
      <drake:proximity_properties>
        <drake:mu_dynamic value="1.0" />
        <drake:mu_static value="1.0" />
        <drake:point_contact_stiffness value="100000.0" />
      </drake:proximity_properties>
    </collision>
  </link>
  <link name="r_elbow_1">
    <inertial>
      <origin xyz="-0.09109554879404246 0.018548699773744536 0.009156259093294877" rpy="0 0 0" />
      <mass value="1.1871535" />
      <inertia ixx="0.0010831007198083612" ixy="-0.00030903062062092104" ixz="0.001562625340398093" iyy="0.006967527627349536" iyz="0.0001344045473826576" izz="0.006360549293369888" />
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
      <origin xyz="0.25842453747276434 0.022499900000000017 -0.08477376971674593" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_forearm_prt-binary.obj" />
      </geometry>
      <material name="r_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.25842453747276434 0.02249989999999996 -0.08477376971674594" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_r_wrist_pitch_prt-binary.obj" />
      </geometry>
      <material name="r_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.2584245374727644 0.02249989999999996 -0.08477376971674593" rpy="0 0 0" />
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
      <origin xyz="0.0910405255770089 0.02987170464708129 0.009192132872241365" rpy="0 0 0" />
      <mass value="1.1881092" />
      <inertia ixx="0.001087443361515584" ixy="0.0003082660419673513" ixz="-0.0015702615227851451" iyy="0.006967893658574385" iyz="0.00013547489983658693" izz="0.00635577230460459" />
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
      <origin xyz="-0.25842453747276434 0.03399990000000003 -0.08477376971674593" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_forearm_prt-binary.obj" />
      </geometry>
      <material name="l_forearm_color">
        <color rgba="0.635 0.137 0.114 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.2584245374727644 0.03399989999999997 -0.08477376971674594" rpy="0 0 0" />
      <geometry>
        <mesh filename="meshes_body/sim_sea_2-5_l_wrist_pitch_prt-binary.obj" />
      </geometry>
      <material name="l_wrist_1_color">
        <color rgba="0.9 0.9 0.9 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.25842453747276434 0.03399989999999997 -0.08477376971674593" rpy="0 0 0" />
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
    <origin xyz="-0.0009362999999999941 1.3899999999967729e-05 -0.08869999999999995" rpy="0 0 0" />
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
    <origin xyz="-0.0008301999999999962 7.519999999999573e-05 -0.08869999999999995" rpy="0 0 0" />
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
    <origin xyz="-0.12745658415255773 -0.022499900000000003 0.04968102193153808" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 1.0000000000000002 0.0" />
    <parent link="r_shoulder_3" />
    <child link="r_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0.12748942563124968 -0.03399990000000001 0.04968982177683928" rpy="0 0 0" />
    <axis xyz="2.220446049250313e-16 -1.0000000000000002 0.0" />
    <parent link="l_shoulder_3" />
    <child link="l_elbow_1" />
    <limit effort="50000" lower="0.2617993877991494" upper="1.8500490071139892" velocity="50000" />
    <dynamics damping="0.06" friction="0.0" />
  </joint>
  <frame name="root_link_ems_gyro_eb5" link="root_link" xyz="0.0493308 -0.012577100000000023 -0.11569100000000002" rpy="3.141592653589793 1.2915440450258349 3.141592653589793" />
  <frame name="base_link" link="root_link" xyz="0 0 0" rpy="0 0 0" />
  <frame name="r_upper_leg_ft_gyro_3b11" link="r_hip_2" xyz="0.006563800000000002 -0.008586100000000013 -0.059281999999999946" rpy="0 0 1.5707963267948966" />
  <frame name="r_hip_3" link="r_hip_2" xyz="-0.0009362999999999941 1.3899999999969492e-05 -0.07429999999999995" rpy="3.141592653589793 0 0" />
  <frame name="l_upper_leg_ft_gyro_3b12" link="l_hip_2" xyz="0.006669999999999995 -0.008524799999999999 -0.059281999999999946" rpy="0 0 1.5707963267948966" />
  <frame name="l_hip_3" link="l_hip_2" xyz="-0.0008301999999999962 7.519999999999749e-05 -0.07429999999999995" rpy="3.141592653589793 0 0" />
  <frame name="r_leg_ft" link="r_hip_2" xyz="-0.0009362999999999941 1.3899999999969492e-05 -0.07429999999999995" rpy="3.141592653589793 0 0" />
  <frame name="chest_ems_gyro_eb1" link="chest" xyz="0.069201600190735 0.06454800000000001 -0.0635258" rpy="3.1415169122972952 -0.2617993091222473 0.00029264188025468485" />
  <frame name="chest_ems_gyro_eb2" link="chest" xyz="0.016037100190735 0.08755899999999998 -0.0653479" rpy="3.141590501042822 0.26179931981851035 3.1415843367813" />
  <frame name="chest_ems_gyro_eb3" link="chest" xyz="-0.018641699809265 0.064521 -0.0770785" rpy="3.141109162025268 0.26110051647116095 -0.0003090714625555435" />
  <frame name="chest_ems_gyro_eb4" link="chest" xyz="-0.06657839980926501 0.08755899999999998 -0.0518054" rpy="-3.1415905047625503 -0.2617993198185284 3.141584339870295" />
  <frame name="neck_1" link="chest" xyz="-0.014299999809265 0.17279699999999998 0.005311800000000002" rpy="0 0 0" />
  <frame name="l_leg_ft" link="l_hip_2" xyz="-0.0008301999999999962 7.519999999999749e-05 -0.07429999999999995" rpy="3.141592653589793 0 0" />
  <frame name="r_upper_leg_ems_gyro_eb8" link="r_upper_leg" xyz="-0.013078999999999993 0.04040709999999999 -0.035654999999999964" rpy="1.3734007669450157 1.5707963267948961 -0.19739555984988078" />
  <frame name="r_upper_leg_ems_gyro_eb11" link="r_upper_leg" xyz="-0.013081000000000016 -0.040406899999999996 -0.087979" rpy="1.3734007669450157 1.5707963267948961 -0.19739555984988078" />
  <frame name="r_upper_leg_back_contact" link="r_upper_leg" xyz="-0.051199800000000004 0 0.014599999999999946" rpy="0 1.5707963267948963 0" />
  <frame name="r_upper_leg_dh_frame" link="r_upper_leg" xyz="0 0 -0.14582499999999995" rpy="1.5707963267948966 0 0" />
  <frame name="neck_2" link="chest" xyz="0 0.182297 0.02611177" rpy="0 0 0" />
  <frame name="l_upper_leg_ems_gyro_eb6" link="l_upper_leg" xyz="-0.013081000000000016 -0.04040720000000002 -0.087979" rpy="1.3734007669450157 1.5707963267948961 -0.19739555984988078" />
  <frame name="l_upper_leg_ems_gyro_eb10" link="l_upper_leg" xyz="-0.013079 0.04040679999999998 -0.035654999999999964" rpy="-1.570796326794897 -1.570796326794896 0" />
  <frame name="l_upper_leg_back_contact" link="l_upper_leg" xyz="-0.051256699999999995 0 0.014599999999999946" rpy="0 1.5707963267948963 0" />
  <frame name="l_upper_leg_dh_frame" link="l_upper_leg" xyz="0 0 -0.14582499999999995" rpy="1.5707963267948966 0 0" />
  <frame name="r_lower_leg_ems_gyro_eb9" link="r_lower_leg" xyz="0.04450330799999999 0.014343499999999974 -0.08830099999999996" rpy="-3.1415926535897905 -1.3526297834539558 0" />
  <frame name="r_lower_leg_skin_0" link="r_lower_leg" xyz="0.05441169999999998 -0.03121489999999999 -0.002634000000000025" rpy="2.0917380914031725e-06 -1.4153067624694633 2.4864845862208194" />
  <frame name="r_lower_leg_skin_3" link="r_lower_leg" xyz="0.05157878999999999 0.030420499999999996 -0.0028429999999999844" rpy="0 -1.4295105408285231 -2.303914841855387" />
  <frame name="r_lower_leg_skin_4" link="r_lower_leg" xyz="0.05831029999999999 0.016783599999999996 0.007272000000000001" rpy="-2.9863636141769234e-07 -1.256367488755018 -2.758923800870981" />
  <frame name="r_lower_leg_skin_5" link="r_lower_leg" xyz="0.06365039999999998 0.00030939999999998746 -0.0019720000000000293" rpy="0 -1.3865221506831833 -3.1414716980716264" />
  <frame name="r_lower_leg_skin_6" link="r_lower_leg" xyz="0.05208553999999999 0.03044339999999999 -0.022148999999999974" rpy="-3.1415892795257605 -1.4678512341064953 0.8374928890768591" />
  <frame name="r_lower_leg_skin_9" link="r_lower_leg" xyz="0.05982139999999998 0.01679719999999999 -0.03096199999999999" rpy="-3.1415920235620423 -1.3422475532506952 0.37929447771782354" />
  <frame name="r_lower_leg_skin_10" link="r_lower_leg" xyz="0.06446069999999998 0.00034239999999997883 -0.021204999999999974" rpy="3.1415926535539285 -1.4709580354104241 0.00043002167526062784" />
  <frame name="r_lower_leg_skin_11" link="r_lower_leg" xyz="0.060710799999999975 -0.016091600000000025 -0.030884999999999996" rpy="-3.1415921825227295 -1.32811804060386 -0.27213836787954726" />
  <frame name="r_lower_leg_skin_14" link="r_lower_leg" xyz="0.05504769999999998 -0.031175900000000006 -0.02190000000000003" rpy="-3.141591818848249 -1.4650273563521197 -0.6540334071673022" />
  <frame name="r_lower_leg_skin_15" link="r_lower_leg" xyz="0.05917079999999998 -0.016178800000000007 0.0072429999999999994" rpy="4.2748425688188263e-07 -1.2520363307607896 2.8679885947088186" />
  <frame name="r_lower_leg_skin_16" link="r_lower_leg" xyz="0.027287599999999978 -0.050286899999999995 -0.004549000000000025" rpy="1.3307591516187323e-05 -1.5326085351498482 1.9628024283508765" />
  <frame name="r_lower_leg_skin_17" link="r_lower_leg" xyz="0.027874999999999976 -0.05031190000000001 -0.023882000000000014" rpy="-3.1415645262017637 -1.563662402374811 -1.1802250875588614" />
  <frame name="r_lower_leg_skin_19" link="r_lower_leg" xyz="0.03575341 0.041062799999999997 0.006064999999999987" rpy="-8.908777182625727e-07 -1.4349869697782824 -2.158636180167244" />
  <frame name="r_lower_leg_skin_20" link="r_lower_leg" xyz="0.0234419 0.047990799999999986 -0.004952000000000012" rpy="-3.205565495600915e-06 -1.5001551303072314 -1.8675509241250103" />
  <frame name="r_lower_leg_skin_21" link="r_lower_leg" xyz="0.024270400000000004 0.04853779999999998 -0.024276999999999993" rpy="2.296711495675119e-05 -1.5554551388057172 -1.8741197231626965" />
  <frame name="r_lower_leg_skin_28" link="r_lower_leg" xyz="0.04087215999999998 -0.0424399 -0.03275600000000001" rpy="3.141580888653917 -1.5225246216918655 -0.9296810297631277" />
  <frame name="r_lower_leg_skin_29" link="r_lower_leg" xyz="0.03846637999999998 -0.04351590000000001 -0.05242000000000002" rpy="3.1415801704422774 -1.5342984156258153 -0.9154363466305135" />
  <frame name="r_lower_leg_skin_31" link="r_lower_leg" xyz="0.03914639999999998 -0.042270899999999986 0.006327000000000027" rpy="-6.583817471206288e-07 -1.4186494462021593 2.208530329859295" />
  <frame name="r_lower_leg_skin_32" link="r_lower_leg" xyz="0.045983029999999994 0.03258469999999997 -0.080733" rpy="-3.1415901498788315 -1.5223828979770995 0.6459403808870787" />
  <frame name="r_lower_leg_skin_35" link="r_lower_leg" xyz="0.04774867999999998 -0.031231900000000007 -0.08011299999999999" rpy="-3.1415866827530436 -1.517584673322529 -0.541532486468427" />
  <frame name="r_lower_leg_skin_36" link="r_lower_leg" xyz="0.05322409999999998 -0.015601800000000027 -0.088362" rpy="-3.141590341443774 -1.5158726528065043 -0.20740733566009917" />
  <frame name="r_lower_leg_skin_37" link="r_lower_leg" xyz="0.055257199999999985 0.0009643999999999764 -0.078318" rpy="-3.1415818045233417 -1.5231833689799856 0.0075245058306330215" />
  <frame name="r_lower_leg_skin_38" link="r_lower_leg" xyz="0.04880468999999998 -0.03126290000000001 -0.060757000000000005" rpy="3.1415866519890923 -1.515729955403707 -0.542153599589769" />
  <frame name="r_lower_leg_skin_41" link="r_lower_leg" xyz="0.05660089999999998 -0.015912900000000008 -0.049853999999999954" rpy="-3.1415919882510996 -1.4068134359704096 -0.2482330894129008" />
  <frame name="r_lower_leg_skin_42" link="r_lower_leg" xyz="0.05701059999999998 0.000796199999999983 -0.059079999999999966" rpy="3.14158970239263 -1.4352475041611767 0.006879436515041304" />
  <frame name="r_lower_leg_skin_43" link="r_lower_leg" xyz="0.04712543999999999 0.03236529999999998 -0.06136200000000003" rpy="-3.1415913662061947 -1.5384303823718677 0.6242175236666738" />
  <frame name="r_lower_leg_skin_46" link="r_lower_leg" xyz="0.05581569999999999 0.01721639999999998 -0.05018" rpy="-3.1415898780937814 -1.4275988160283246 0.3256077108756128" />
  <frame name="r_lower_leg_skin_47" link="r_lower_leg" xyz="0.052641649999999984 0.017638799999999975 -0.08886" rpy="3.1415896351850217 -1.51690559405793 0.26264042505775587" />
  <frame name="r_lower_leg_skin_49" link="r_lower_leg" xyz="0.04113139 0.03243849999999996 -0.138859" rpy="-3.141589347506918 -1.489961356950246 0.7297635921130914" />
  <frame name="r_lower_leg_skin_50" link="r_lower_leg" xyz="0.04301696299999999 0.03252729999999997 -0.11946899999999999" rpy="3.141590695963142 -1.4990073263616448 0.695784020080876" />
  <frame name="r_lower_leg_skin_51" link="r_lower_leg" xyz="0.05141583999999999 0.01775899999999997 -0.10820600000000002" rpy="-3.1415889017864593 -1.5062847571686897 0.2720799357134951" />
  <frame name="r_lower_leg_skin_52" link="r_lower_leg" xyz="0.052998339999999984 0.001266399999999973 -0.11689500000000003" rpy="-3.1415916404202857 -1.5031867442105085 0.010871726099418666" />
  <frame name="r_lower_leg_skin_53" link="r_lower_leg" xyz="0.05207313999999998 -0.015433900000000028 -0.10765399999999997" rpy="3.1415906398667097 -1.5059530744712215 -0.2114073228916682" />
  <frame name="r_lower_leg_skin_54" link="r_lower_leg" xyz="0.045127099999999976 -0.03074890000000001 -0.11878700000000003" rpy="3.1415882519282152 -1.4974514557145624 -0.5751153744726865" />
  <frame name="r_lower_leg_skin_55" link="r_lower_leg" xyz="0.04350267899999998 -0.030488900000000027 -0.13814300000000007" rpy="3.1415890648626306 -1.4899578703820784 -0.5972199437885275" />
  <frame name="r_lower_leg_skin_56" link="r_lower_leg" xyz="0.049268409999999985 -0.015121000000000037 -0.1462179999999999" rpy="-3.1415892040391995 -1.491248198275157 -0.22348447640041091" />
  <frame name="r_lower_leg_skin_60" link="r_lower_leg" xyz="0.04836967999999999 0.018055999999999968 -0.14693799999999996" rpy="-3.141591733372508 -1.4898596852742692 0.30295187195442574" />
  <frame name="r_lower_leg_skin_61" link="r_lower_leg" xyz="0.051619539999999985 0.0014265999999999723 -0.13616899999999993" rpy="-3.141591009251115 -1.4960209708613401 0.013201427520491027" />
  <frame name="head" link="chest" xyz="0 0.15995299999999998 0.005311800000000002" rpy="0 0 0" />
  <frame name="l_lower_leg_ems_gyro_eb7" link="l_lower_leg" xyz="0.04450335399999999 0.011818499999999968 -0.08830099999999996" rpy="-3.1415926535897905 -1.3526297834539558 0" />
  <frame name="imu_frame" link="chest" xyz="0.009500000190735 0.293397 0.014611799999999998" rpy="-1.4288992721907325 1.570796326794896 0.14189705460416369" />
  <frame name="head_imu_0" link="chest" xyz="0.009500000190735 0.293397 0.014611799999999998" rpy="-1.4288992721907325 1.570796326794896 0.14189705460416369" />
  <frame name="r_arm_ft" link="r_shoulder_3" xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
  <frame name="r_arm_ft_imu" link="r_shoulder_3" xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
  <frame name="r_upper_arm" link="r_shoulder_3" xyz="-0.05089730176650909 0 0.029167029620599215" rpy="0 -1.3089970069677397 0" />
  <frame name="l_arm_ft" link="l_shoulder_3" xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
  <frame name="l_arm_ft_imu" link="l_shoulder_3" xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
  <frame name="l_upper_arm" link="l_shoulder_3" xyz="0.05093014324520106 0 0.029175829465900395" rpy="0 -1.3089970069677395 3.1415926535897927" />
  <frame name="r_foot_ft_gyro_3b14" link="r_ankle_2" xyz="0.0040000999999999926 -0.00860000000000001 -0.045282000000000044" rpy="0 0 1.5707963267948966" />
  <frame name="r_foot" link="r_ankle_2" xyz="-0.003500000000000003 0 -0.0605" rpy="3.141592653589793 0 0" />
  <frame name="l_foot_ft_gyro_3b13" link="l_ankle_2" xyz="0.0040001999999999885 -0.008600000000000003 -0.045282000000000044" rpy="0 0 1.5707963267948966" />
  <frame name="l_foot" link="l_ankle_2" xyz="-0.003500000000000003 0 -0.0605" rpy="3.141592653589793 0 0" />
  <frame name="r_foot_ft" link="r_ankle_2" xyz="-0.003500000000000003 0 -0.0605" rpy="3.141592653589793 0 0" />
  <frame name="r_sole" link="r_ankle_2" xyz="0 0 -0.0645" rpy="0 0 0" />
  <frame name="r_sole_skin_0" link="r_ankle_2" xyz="0.11209999999999998 0.007499999999999992 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_1" link="r_ankle_2" xyz="0.09774239999999998 -0.0054276000000000055 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_2" link="r_ankle_2" xyz="0.10175929999999997 -0.024325399999999997 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_3" link="r_ankle_2" xyz="0.08740169999999997 -0.03725289999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_4" link="r_ankle_2" xyz="0.06902729999999997 -0.03128289999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_8" link="r_ankle_2" xyz="0.04663603999999998 -0.006414799999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_9" link="r_ankle_2" xyz="0.04261918999999999 0.012483000000000006 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_10" link="r_ankle_2" xyz="0.05697669999999999 0.0254106 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_11" link="r_ankle_2" xyz="0.07535119999999998 0.019440400000000004 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_12" link="r_ankle_2" xyz="0.07936799999999998 0.0005426000000000033 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_13" link="r_ankle_2" xyz="0.06501049999999997 -0.012385000000000009 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_14" link="r_ankle_2" xyz="0.08970869999999999 0.032368 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_15" link="r_ankle_2" xyz="0.10808309999999997 0.0263978 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_17" link="r_ankle_2" xyz="-0.03318549999999999 -0.03325689999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_18" link="r_ankle_2" xyz="-0.051559900000000006 -0.027286999999999978 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_19" link="r_ankle_2" xyz="-0.05557670000000001 -0.008389200000000015 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_20" link="r_ankle_2" xyz="-0.04121920000000001 0.004538399999999983 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_21" link="r_ankle_2" xyz="0.03227849999999999 -0.01934240000000001 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_22" link="r_ankle_2" xyz="0.024244799999999993 0.018453200000000003 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_24" link="r_ankle_2" xyz="-0.0084872 0.011495800000000006 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_25" link="r_ankle_2" xyz="0.009887199999999999 0.005525599999999991 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_26" link="r_ankle_2" xyz="0.013904099999999989 -0.013372200000000002 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_27" link="r_ankle_2" xyz="-0.0004535000000000164 -0.026299799999999998 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_28" link="r_ankle_2" xyz="-0.018827899999999995 -0.020329600000000003 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_sole_skin_29" link="r_ankle_2" xyz="-0.0228448 -0.0014317999999999978 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="r_foot_dh_frame" link="r_ankle_2" xyz="-0.003500000000000003 0 -0.0645" rpy="3.333999742949345e-11 -1.5707926535897934 3.141592653556453" />
  <frame name="r_forearm" link="r_elbow_1" xyz="-0.0384624299026574 0.022499900000000017 -0.0052231681940338075" rpy="0 0 0" />
  <frame name="l_forearm" link="l_elbow_1" xyz="0.03846242990265739 0.03399990000000003 -0.0052231681940338075" rpy="0 0 0" />
  <frame name="l_foot_ft" link="l_ankle_2" xyz="-0.003500000000000003 0 -0.0605" rpy="3.141592653589793 0 0" />
  <frame name="l_sole" link="l_ankle_2" xyz="0 0 -0.0645" rpy="0 0 0" />
  <frame name="l_sole_skin_0" link="l_ankle_2" xyz="0.046636089999999984 0.006414799999999997 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_1" link="l_ankle_2" xyz="0.06501049999999998 0.012385499999999992 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_2" link="l_ankle_2" xyz="0.06902739999999999 0.031282799999999986 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_3" link="l_ankle_2" xyz="0.08740179999999999 0.03725379999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_4" link="l_ankle_2" xyz="0.10175929999999997 0.024325399999999983 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_8" link="l_ankle_2" xyz="0.11209999999999998 -0.007499500000000007 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_9" link="l_ankle_2" xyz="0.10808319999999996 -0.02639729999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_10" link="l_ankle_2" xyz="0.08970879999999998 -0.032367999999999994 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_11" link="l_ankle_2" xyz="0.07535119999999998 -0.019439899999999996 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_12" link="l_ankle_2" xyz="0.07936809999999997 -0.0005426000000000051 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_13" link="l_ankle_2" xyz="0.09774249999999998 0.005428100000000004 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_14" link="l_ankle_2" xyz="0.05697679999999998 -0.02541059999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_15" link="l_ankle_2" xyz="0.04261922999999998 -0.012482499999999995 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_17" link="l_ankle_2" xyz="-0.041219100000000015 -0.004538500000000002 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_18" link="l_ankle_2" xyz="-0.055576699999999986 0.008389699999999984 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_19" link="l_ankle_2" xyz="-0.051559799999999996 0.027286999999999978 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_20" link="l_ankle_2" xyz="-0.03318539999999998 0.03325779999999999 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_21" link="l_ankle_2" xyz="0.024244799999999983 -0.0184533 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_22" link="l_ankle_2" xyz="0.03227849999999999 0.019342899999999996 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_24" link="l_ankle_2" xyz="-0.0004534000000000066 0.02630029999999997 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_25" link="l_ankle_2" xyz="0.013904099999999992 0.013372199999999985 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_26" link="l_ankle_2" xyz="0.009887299999999988 -0.005525100000000006 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_27" link="l_ankle_2" xyz="-0.008487100000000004 -0.011495900000000005 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_28" link="l_ankle_2" xyz="-0.022844700000000003 0.0014322999999999966 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_sole_skin_29" link="l_ankle_2" xyz="-0.0188279 0.020329600000000003 -0.06800000000000006" rpy="3.141592653589793 0 0" />
  <frame name="l_foot_dh_frame" link="l_ankle_2" xyz="-0.003500000000000003 0 -0.0645" rpy="3.333999742949345e-11 -1.5707926535897934 3.141592653556453" />
  <frame name="r_forearm_skin_0" link="r_elbow_1" xyz="-0.08391175856448704 0.05257690000000001 -0.011509728573048026" rpy="1.6918152229167887 -0.27102674434071783 -3.0688043822713253" />
  <frame name="r_forearm_skin_1" link="r_elbow_1" xyz="-0.07183532348522775 0.051325900000000035 -0.025068854965129322" rpy="1.8669402327820508 -0.2744425337639908 -3.0994697798425186" />
  <frame name="r_forearm_skin_2" link="r_elbow_1" xyz="-0.05316132288788376 0.05377889999999999 -0.02123490203109415" rpy="1.7284728701922571 -0.26401521911581066 -3.127332606870116" />
  <frame name="r_forearm_skin_3" link="r_elbow_1" xyz="-0.08402972352466356 -0.008391099999999985 -0.011553177487540273" rpy="-1.6948728085876992 -0.26975772710448953 3.0795974357388127" />
  <frame name="r_forearm_skin_4" link="r_elbow_1" xyz="-0.10199506320227493 -0.005616399999999994 -0.014221010774693663" rpy="-1.8073496019352642 -0.03931317963272516 2.9799764363205914" />
  <frame name="r_forearm_skin_5" link="r_elbow_1" xyz="-0.10728362409945393 0.004551600000000017 -0.02833650437310631" rpy="-2.541047580603648 -0.38562726064167885 3.05486989666946" />
  <frame name="r_forearm_skin_6" link="r_elbow_1" xyz="-0.07185727352813112 -0.007047999999999985 -0.025055726537327763" rpy="-1.8662816465326073 -0.27288633618099856 3.104485850211511" />
  <frame name="r_forearm_skin_7" link="r_elbow_1" xyz="-0.053184855910084365 -0.009442299999999987 -0.02115581646435719" rpy="-1.725646408570656 -0.26399290072226816 3.1272125426644664" />
  <frame name="r_forearm_skin_8" link="r_elbow_1" xyz="-0.0613152927580845 0.012713700000000008 -0.047108314568984455" rpy="-2.9480197913728667 -0.27060509051232057 3.1398055728463077" />
  <frame name="r_forearm_skin_9" link="r_elbow_1" xyz="-0.07606570337094207 0.0035449000000000036 -0.0392395053126802" rpy="-2.584065177076055 -0.2933217195995048 3.121284073962177" />
  <frame name="r_forearm_skin_10" link="r_elbow_1" xyz="-0.09269095099141048 0.012713800000000025 -0.0373700764806275" rpy="-2.94123313405522 -0.32830447192219026 3.12762637539622" />
  <frame name="r_forearm_skin_11" link="r_elbow_1" xyz="-0.09268652110502432 0.031542900000000026 -0.03736629413920906" rpy="2.9392983595663433 -0.3291013897448521 -3.127319164460641" />
  <frame name="r_forearm_skin_12" link="r_elbow_1" xyz="-0.076061893289494 0.04071590000000003 -0.039242286190124376" rpy="2.583035059640638 -0.29483050206974415 -3.120265803141759" />
  <frame name="r_forearm_skin_13" link="r_elbow_1" xyz="-0.06131751674317613 0.031547900000000004 -0.04711506911488423" rpy="2.948966791979468 -0.27058394718877915 -3.139818803522144" />
  <frame name="r_forearm_skin_14" link="r_elbow_1" xyz="-0.10723275753905807 0.039659900000000026 -0.028247124045105727" rpy="2.4804499186777247 -0.29554256628052245 -2.918773491387445" />
  <frame name="r_forearm_skin_15" link="r_elbow_1" xyz="-0.10184107186882728 0.04964490000000002 -0.014017222749473774" rpy="1.8049276974140636 -0.289783281915754 -3.027658914283702" />
  <frame name="r_forearm_skin_16" link="r_elbow_1" xyz="-0.07638725177263242 0.05298690000000003 0.01541378216644012" rpy="1.4128000702560048 -0.25082462138972744 -3.0657274234313623" />
  <frame name="r_forearm_skin_17" link="r_elbow_1" xyz="-0.09277948478479484 0.050224900000000045 0.02510595582382848" rpy="1.2722371620529929 -0.23059304703026898 -3.031955428370696" />
  <frame name="r_forearm_skin_19" link="r_elbow_1" xyz="-0.07658904061642666 -0.008794199999999974 0.015467437199011023" rpy="-1.4156088870322083 -0.2525692902263516 3.0771521788870553" />
  <frame name="r_forearm_skin_22" link="r_elbow_1" xyz="-0.09287982494478539 -0.006222399999999989 0.025380583466816358" rpy="-1.26582427279506 -0.23432815137878316 3.0478831797095465" />
  <frame name="r_forearm_skin_24" link="r_elbow_1" xyz="-0.10849696185906262 0.012783500000000031 0.04484594051997926" rpy="-0.23489327644017122 -0.03881729939817664 3.0867634545899256" />
  <frame name="r_forearm_skin_25" link="r_elbow_1" xyz="-0.09206235153215023 0.004276100000000005 0.04024664431048758" rpy="-0.564295527714676 -0.13698027219744066 3.05963182792421" />
  <frame name="r_forearm_skin_28" link="r_elbow_1" xyz="-0.09204835711741569 0.03991190000000003 0.04012886920294682" rpy="0.5907706440800045 -0.053160722606293384 3.1059708116712708" />
  <frame name="r_forearm_skin_29" link="r_elbow_1" xyz="-0.10849801040579111 0.031453900000000035 0.04478793542925648" rpy="0.24863098220864188 -0.03831365567858803 -3.0832899911631824" />
  <frame name="r_forearm_dh_frame" link="r_elbow_1" xyz="-0.1413335322760385 0.022506900000000038 0.022341053117030867" rpy="-0.26179931982715643 0 -1.5707963267948968" />
  <frame name="r_wrist_1" link="r_elbow_1" xyz="-0.1419676387756827 0.022506900000000038 0.019974534799521163" rpy="0 0 0" />
  <frame name="l_forearm_skin_0" link="l_elbow_1" xyz="0.08391175856448706 0.0016830000000000317 -0.011509728573048026" rpy="1.6918152229167882 -0.27102674434071783 0.07278827131846854" />
  <frame name="l_forearm_skin_1" link="l_elbow_1" xyz="0.07183532348522775 0.0029337000000000113 -0.025068854965129322" rpy="1.8669402327820508 -0.27444253376399064 0.04212287374727497" />
  <frame name="l_forearm_skin_2" link="l_elbow_1" xyz="0.053161322887883763 0.0004815000000000236 -0.02123490203109415" rpy="1.728472870192258 -0.2640152191158104 0.014260046719677621" />
  <frame name="l_forearm_skin_3" link="l_elbow_1" xyz="0.08402972352466355 0.06265090000000004 -0.011553177487540273" rpy="-1.6948728085877 -0.26975772710448953 -0.06199521785098028" />
  <frame name="l_forearm_skin_4" link="l_elbow_1" xyz="0.10199506320227489 0.05987690000000004 -0.014221010774693663" rpy="-1.8174787010829498 -0.28740688488516286 -0.09983161528264384" />
  <frame name="l_forearm_skin_5" link="l_elbow_1" xyz="0.10728362409945391 0.04970890000000003 -0.02833650437310631" rpy="-2.541047580603648 -0.38562726064167896 -0.08672275692033216" />
  <frame name="l_forearm_skin_6" link="l_elbow_1" xyz="0.0718572735281311 0.061307900000000054 -0.025055726537327763" rpy="-1.8662816465326073 -0.27288633618099856 -0.03710680337828187" />
  <frame name="l_forearm_skin_7" link="l_elbow_1" xyz="0.053184855910084344 0.0637019 -0.02115581646435719" rpy="-1.7256464085706567 -0.26399290072226816 -0.014380110925327094" />
  <frame name="l_forearm_skin_8" link="l_elbow_1" xyz="0.06131529275808449 0.041545900000000024 -0.047108314568984455" rpy="-2.9480197913728667 -0.2706050905123207 -0.0017870807434849922" />
  <frame name="l_forearm_skin_9" link="l_elbow_1" xyz="0.07606570337094205 0.050714900000000035 -0.0392395053126802" rpy="-2.5840651770760545 -0.29332171959950476 -0.020308579627615675" />
  <frame name="l_forearm_skin_10" link="l_elbow_1" xyz="0.09269095099141046 0.04154590000000004 -0.0373700764806275" rpy="-2.94123313405522 -0.3283044719221903 -0.013966278193572768" />
  <frame name="l_forearm_skin_11" link="l_elbow_1" xyz="0.0926865211050243 0.022716700000000034 -0.03736629413920906" rpy="2.9392983595663433 -0.32910138974485237 0.014273489129152495" />
  <frame name="l_forearm_skin_12" link="l_elbow_1" xyz="0.07606189328949402 0.013544300000000009 -0.039242286190124376" rpy="2.583035059640638 -0.2948305020697442 0.021326850448034618" />
  <frame name="l_forearm_skin_13" link="l_elbow_1" xyz="0.06131751674317612 0.022712100000000027 -0.04711506911488423" rpy="2.948966791979468 -0.2705839471887793 0.0017738500676491853" />
  <frame name="l_forearm_skin_14" link="l_elbow_1" xyz="0.10723275753905806 0.01460000000000003 -0.028247124045105727" rpy="2.5246225036344367 -0.3877945117708608 0.09129241116830267" />
  <frame name="l_forearm_skin_15" link="l_elbow_1" xyz="0.10184107186882727 0.004615600000000025 -0.014017222749473774" rpy="1.8049276974140636 -0.28978328191575403 0.11393373930609196" />
  <frame name="l_forearm_skin_16" link="l_elbow_1" xyz="0.07638725177263243 0.001273100000000027 0.01541378216644012" rpy="1.4128000702560044 -0.25082462138972744 0.0758652301584316" />
  <frame name="l_forearm_skin_17" link="l_elbow_1" xyz="0.09277948478479485 0.004035300000000033 0.02510595582382848" rpy="1.2722371620529929 -0.23059304703026898 0.10963722521909769" />
  <frame name="l_forearm_skin_19" link="l_elbow_1" xyz="0.07658904061642664 0.06305390000000002 0.015467437199011023" rpy="-1.4156088870322083 -0.2525692902263517 -0.06444047470273728" />
  <frame name="l_forearm_skin_22" link="l_elbow_1" xyz="0.09287982494478536 0.060482900000000034 0.025380583466816358" rpy="-1.2658242727950597 -0.23432815137878313 -0.09370947388024642" />
  <frame name="l_forearm_skin_24" link="l_elbow_1" xyz="0.1084969618590626 0.04147690000000004 0.04484594051997926" rpy="-0.23489327644017155 -0.03881729939817665 -0.054829198999867323" />
  <frame name="l_forearm_skin_25" link="l_elbow_1" xyz="0.09206235153215021 0.04998390000000005 0.04024664431048758" rpy="-0.5642955277146757 -0.1369802721974407 -0.08196082566558266" />
  <frame name="l_forearm_skin_28" link="l_elbow_1" xyz="0.0920483571174157 0.014347700000000019 0.04012886920294682" rpy="0.5793111069492733 -0.13399430677809196 0.0867597858311853" />
  <frame name="l_forearm_skin_29" link="l_elbow_1" xyz="0.1084980104057911 0.022806300000000043 0.04478793542925648" rpy="0.24863098220864194 -0.03831365567858803 0.05830266242661146" />
  <frame name="l_forearm_dh_frame" link="l_elbow_1" xyz="0.14133353227603848 0.03400690000000005 0.022341053117030867" rpy="2.879793333762637 0 1.570796326794897" />
  <frame name="l_wrist_1" link="l_elbow_1" xyz="0.14188999308184871 0.03400690000000005 0.02026431255268562" rpy="0 0 0" />
  <frame name="r_hand" link="r_elbow_1" xyz="-0.14133353227603848 0.0030070000000000374 0.022341053117030867" rpy="0 0 0" />
  <frame name="l_hand" link="l_elbow_1" xyz="0.1412558865822045 0.014507000000000048 0.022630830870195323" rpy="0 0 0" />
  <frame name="r_hand_dh_frame" link="r_elbow_1" xyz="-0.19898783011888213 -0.0025497999999999493 0.03603488542536138" rpy="-1.5707963267948966 -0.26179931982715615 3.141592653589793" />
  <frame name="l_hand_dh_frame" link="l_elbow_1" xyz="0.19891018442504815 0.008950200000000061 0.03632466317852584" rpy="-1.5707963267948966 -0.26179931982715615 0" />
  <frame name="l_sole_contact" link="l_ankle_2" xyz="0 0 -0.075" rpy="0 0 0" />
  <frame name="r_sole_contact" link="r_ankle_2" xyz="0 0 -0.075" rpy="0 0 0" />
  <frame name="l_upper_leg_contact" link="l_upper_leg" xyz="-0.052 0 0" rpy="0 1.5707963267948966 0" />
  <frame name="r_upper_leg_contact" link="r_upper_leg" xyz="-0.052 0 0" rpy="0 1.5707963267948966 0" />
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
