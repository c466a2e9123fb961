<?xml version="1.0"?>
<!-- A test leg shaped like a mini cheetah's (abduction, hip, knee; thigh 0.209 m, shank 0.175 m): the joints
     pitch about −y, the thigh carries a fixed rotor link turned about x, the COMs sit off the segments and out
     of the plane, the inertial frames are turned, and the foot hangs from the shank through a fixed joint. The
     abduction joint above the hip belongs to the body and is not part of the leg.
     tests/mujoco hands MuJoCo the inertials in principal axes (see principal_inertials there). -->
<robot name="two_segment_test_leg">
  <link name="trunk">
    <inertial><origin xyz="0 0 0"/><mass value="3.3"/><inertia ixx="0.011" ixy="0" ixz="0" iyy="0.036" iyz="0" izz="0.042"/></inertial>
  </link>
  <joint name="abad" type="revolute">
    <parent link="trunk"/><child link="abad_link"/>
    <origin xyz="0.19 -0.049 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="18" velocity="40"/>
  </joint>
  <link name="abad_link">
    <inertial><origin xyz="0 -0.036 0"/><mass value="0.54"/><inertia ixx="0.00038" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/></inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="abad_link"/><child link="thigh"/>
    <origin xyz="0 -0.062 0"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="18" velocity="40"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0.012 0.016 -0.02" rpy="0.0625 -0.125 0.1875"/>
      <mass value="0.634"/>
      <inertia ixx="0.0020" ixy="0" ixz="0" iyy="0.0021" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <joint name="thigh_rotor_mount" type="fixed">
    <parent link="thigh"/><child link="thigh_rotor"/>
    <origin xyz="0 -0.03 -0.01" rpy="0.3 0 0"/>
  </joint>
  <link name="thigh_rotor">
    <inertial><origin xyz="0.004 0 0.002"/><mass value="0.055"/><inertia ixx="0.000033" ixy="0" ixz="0" iyy="0.000063" iyz="0" izz="0.000033"/></inertial>
  </link>
  <joint name="knee" type="revolute">
    <parent link="thigh"/><child link="shank"/>
    <origin xyz="0.015 0 -0.2085"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="26" velocity="26"/>
  </joint>
  <link name="shank">
    <inertial>
      <origin xyz="-0.006 0 -0.061" rpy="0 0.25 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.00026" iyz="0" izz="0.00003"/>
    </inertial>
  </link>
  <joint name="foot_mount" type="fixed">
    <parent link="shank"/><child link="foot"/>
    <origin xyz="0 0 -0.175"/>
  </joint>
  <link name="foot">
    <inertial><origin xyz="0 0 0.005"/><mass value="0.015"/><inertia ixx="0.0000025" ixy="0" ixz="0" iyy="0.0000025" iyz="0" izz="0.0000025"/></inertial>
  </link>
</robot>
