<?xml version="1.0"?>
<!-- The left leg of Agility Robotics' Cassie, a three-segment leg with a foot segment (the tarsus): thigh 0.12 m,
     shin 0.500 m, tarsus 0.410 m in the leg's plane.
     Source: UMich-BipedLab/cassie_description, urdf/cassie.urdf (Ross Hartley, 2016; generated from
     cassie.xacro), the left leg's links and joints with their inertial values and joint origins unchanged:
       pelvis 10.33 kg; left_pelvis_rotation 1.82 kg; left_hip 1.17 kg; left_thigh 5.52 kg; left_knee 0.758 kg;
       left_shin 0.577 kg; left_tarsus 0.782 kg; left_toe 0.15 kg (the right leg, not in this file, is the
       mirror image: 10.777 kg);
       knee_joint_left xyz (0.12, 0, 0.0045) in left_thigh; fixed_knee_to_shin_left (0.0607, 0.0474, 0);
       ankle_joint_left (0.4348, 0.02, 0) in left_shin; toe_joint_left (0.408, -0.04, 0) in left_tarsus.
     That description already lumps Cassie's closed-chain parts into the open tree (its README: the knee
     spring into the knee, the achilles rod into the shin, the toe crank and plantar rod into the tarsus) and
     treats the springs as rigid. Changes made here: visuals, the right leg and the transmissions removed;
     toe_joint_left made fixed (the toe held at its zero angle, so the foot segment runs from the ankle to the
     toe joint, whose origin is the contact point). The achilles rod makes Cassie's tarsus follow the thigh
     (the description's README: tarsus = 13 deg - knee when the springs are undeflected), which is what
     seareq's pantograph posture rule holds exactly.
     The stance chain: urdf_joints hip_flexion_left, knee_joint_left, ankle_joint_left, urdf_tip left_toe.
     Its segments weigh 5.52 (thigh), 1.335 (knee output + shin) and 0.932 kg (tarsus + toe); everything else
     of the robot, 31.88 - 7.787 = 24.10 kg, is the body the stance leg carries (cassie-left-leg.toml). -->
<robot name="cassie_left_leg">
  <link name="pelvis">
    <inertial><origin rpy="0 0 0" xyz=".0507 0 .0284"/><mass value="10.33"/>
      <inertia ixx=".0942" ixy=".000169" ixz=".015" iyy=".084" iyz=".000516" izz=".113"/></inertial>
  </link>
  <link name="left_pelvis_abduction">
    <inertial><origin rpy="0 0 0" xyz="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="left_pelvis_rotation">
    <inertial><origin rpy="0 0 0" xyz=".0257 0.0001 .0179"/><mass value="1.82"/>
      <inertia ixx=".00272" ixy="7.03e-07" ixz=".00000153" iyy=".00559" iyz="2.61e-06" izz=".004640"/></inertial>
  </link>
  <link name="left_hip">
    <inertial><origin rpy="0 0 0" xyz="-.0557 0 0"/><mass value="1.17"/>
      <inertia ixx=".000842" ixy=".000000246" ixz="-.000000625" iyy=".006080" iyz="-.00000004" izz=".006440"/></inertial>
  </link>
  <link name="left_thigh">
    <inertial><origin rpy="0 0 0" xyz=".0598 .0001 -0.0358"/><mass value="5.52"/>
      <inertia ixx=".018" ixy=".000284" ixz="-0.0117" iyy=".0563" iyz="-1.93e-05" izz=".0498"/></inertial>
  </link>
  <link name="left_knee">
    <inertial><origin rpy="0 0 0" xyz=".023 .0321 -0.0022"/><mass value=".758"/>
      <inertia ixx=".002160" ixy=".000956" ixz="2.84e-06" iyy=".00144" iyz="7.39e-07" izz=".00334"/></inertial>
  </link>
  <link name="left_shin">
    <inertial><origin rpy="0 0 0" xyz=".1834 .0012 0.0002"/><mass value=".577"/>
      <inertia ixx=".000360" ixy=".000334" ixz="-1.94e-07" iyy=".0341" iyz="2.65e-07" izz=".0341"/></inertial>
  </link>
  <link name="left_tarsus">
    <inertial><origin rpy="0 0 0" xyz=".1105 -.0306 -0.0013"/><mass value=".782"/>
      <inertia ixx=".00113" ixy="-.00288" ixz="-6.33e-05" iyy=".0231" iyz="3.62e-05" izz=".0239"/></inertial>
  </link>
  <link name="left_toe">
    <inertial><origin rpy="0 0 0" xyz=".0047 .0275 -0.0001"/><mass value=".15"/>
      <inertia ixx=".000287" ixy="-.0000986" ixz="-1.46e-06" iyy=".000171" iyz="1.72e-07" izz=".000449"/></inertial>
  </link>
  <joint name="fixed_left" type="fixed">
    <origin rpy="0 1.57079632679 0" xyz="0.021 0.135 0"/>
    <parent link="pelvis"/><child link="left_pelvis_abduction"/>
  </joint>
  <joint name="hip_abduction_left" type="continuous">
    <origin rpy="0 -1.57079632679 0" xyz="0 0 -0.07"/><axis xyz="1 0 0"/>
    <parent link="left_pelvis_abduction"/><child link="left_pelvis_rotation"/>
    <limit effort="4.5" lower="-0.2618" upper="0.3927" velocity="12.1475"/>
  </joint>
  <joint name="hip_rotation_left" type="continuous">
    <origin rpy="0 1.57079632679 -1.57079632679" xyz="0 0 -0.09"/><axis xyz="-1 0 0"/>
    <parent link="left_pelvis_rotation"/><child link="left_hip"/>
    <limit effort="4.5" lower="-0.3927" upper="0.3927" velocity="12.1475"/>
  </joint>
  <joint name="hip_flexion_left" type="continuous">
    <origin rpy="0 0 0" xyz="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="left_hip"/><child link="left_thigh"/>
    <limit effort="12.2" lower="-0.8727" upper="1.3963" velocity="8.5085"/>
  </joint>
  <joint name="knee_joint_left" type="continuous">
    <origin rpy="0 0 0" xyz="0.12 0 0.0045"/><axis xyz="0 0 1"/>
    <parent link="left_thigh"/><child link="left_knee"/>
    <limit effort="12.2" lower="-2.8623" upper="-0.6458" velocity="8.5085"/>
  </joint>
  <joint name="fixed_knee_to_shin_left" type="fixed">
    <origin rpy="0 0 0" xyz="0.0607 0.0474 0"/>
    <parent link="left_knee"/><child link="left_shin"/>
  </joint>
  <joint name="ankle_joint_left" type="continuous">
    <origin rpy="0 0 0" xyz="0.4348 0.02 0"/><axis xyz="0 0 1"/>
    <parent link="left_shin"/><child link="left_tarsus"/>
    <limit effort="0" lower="-100" upper="100" velocity="100"/>
  </joint>
  <joint name="toe_joint_left" type="fixed">
    <origin rpy="0 0 0" xyz="0.408 -0.04 0"/>
    <parent link="left_tarsus"/><child link="left_toe"/>
  </joint>
</robot>
