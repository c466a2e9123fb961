<?xml version="1.0"?>
<!-- The paper's three-link leg (docs/method.md §4, Table 2) as a URDF: thigh, shin and foot of 0.25 m and
     0.5 kg each, every mass a point at the link's upper end in the stance chain (the hip, knee and ankle: the
     paper's I_zz = m L² about the lower joint). The zero configuration hangs the leg straight down from the
     hip; the joints pitch about y, x points forward, z up. The body's 3.0 kg is the config's body_mass_kg
     (seareq does not read the body from the URDF). Imported with the joints hip, knee, ankle and the tip link
     foot_tip, it gives the TOML paper leg's chain bit for bit (tests/io/urdf_test.cpp);
     examples/paper-leg.toml runs the paper study with it (urdf = "paper-leg.urdf"). -->
<robot name="paper_leg">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="hip" type="continuous">
    <parent link="body"/>
    <child link="thigh"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="knee" type="continuous">
    <parent link="thigh"/>
    <child link="shin"/>
    <origin xyz="0 0 -0.25"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="shin">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="ankle" type="continuous">
    <parent link="shin"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.25"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="foot_tip_joint" type="fixed">
    <parent link="foot"/>
    <child link="foot_tip"/>
    <origin xyz="0 0 -0.25"/>
  </joint>
  <link name="foot_tip"/>
</robot>
