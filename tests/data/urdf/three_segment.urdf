<?xml version="1.0"?>
<!-- A test leg with three pitch joints whose frames are turned about the pitch axis (so the zero configuration
     is bent), the knee's axis reversed, inertial frames turned in all three angles with products of inertia, a fixed
     motor link and a massless sensor frame on the thigh, and the contact point two fixed joints below the
     foot, which carries a toe mass. -->
<robot name="three_segment_test_leg">
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="hip_pitch" type="revolute">
    <parent link="base"/><child link="thigh"/>
    <origin xyz="0.2 0.1 -0.05" rpy="0 0.4 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="80" velocity="20"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0.02 0.03 -0.12" rpy="0.125 0.25 0.3125"/>
      <mass value="1.2"/>
      <inertia ixx="0.012" ixy="0.0004" ixz="-0.0003" iyy="0.011" iyz="0.0002" izz="0.003"/>
    </inertial>
  </link>
  <joint name="thigh_motor_mount" type="fixed">
    <parent link="thigh"/><child link="thigh_motor"/>
    <origin xyz="0 0.05 -0.02" rpy="0 0 1.0"/>
  </joint>
  <link name="thigh_motor">
    <inertial><origin xyz="0.01 0 0"/><mass value="0.45"/><inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/></inertial>
  </link>
  <joint name="imu_mount" type="fixed">
    <parent link="thigh"/><child link="imu_frame"/>
    <origin xyz="0 0 -0.1"/>
  </joint>
  <link name="imu_frame"/>
  <joint name="knee" type="revolute">
    <parent link="thigh"/><child link="shank"/>
    <origin xyz="0.01 0 -0.3" rpy="0 -0.9 0"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" effort="80" velocity="20"/>
  </joint>
  <link name="shank">
    <inertial>
      <origin xyz="-0.01 -0.005 -0.14" rpy="-0.1875 0.125 0.0625"/>
      <mass value="0.35"/>
      <inertia ixx="0.0032" ixy="0.0001" ixz="0.0002" iyy="0.0031" iyz="-0.0001" izz="0.001"/>
    </inertial>
  </link>
  <joint name="ankle" type="continuous">
    <parent link="shank"/><child link="foot"/>
    <origin xyz="-0.02 0.01 -0.28" rpy="0 0.5 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0.03 0 -0.04"/>
      <mass value="0.12"/>
      <inertia ixx="0.00006" ixy="0" ixz="0.00001" iyy="0.00008" iyz="0" izz="0.00003"/>
    </inertial>
  </link>
  <joint name="toe_mount" type="fixed">
    <parent link="foot"/><child link="toe"/>
    <origin xyz="0.05 0 -0.08"/>
  </joint>
  <link name="toe">
    <inertial><origin xyz="0 0 0"/><mass value="0.04"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
  </link>
  <joint name="contact_mount" type="fixed">
    <parent link="toe"/><child link="foot_contact"/>
    <origin xyz="0 0 -0.02"/>
  </joint>
  <link name="foot_contact"/>
</robot>
