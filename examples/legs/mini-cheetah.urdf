<?xml version="1.0"?>
<!-- One leg (front left) of MIT's Mini Cheetah, a two-segment leg: thigh 0.209 m, shank 0.175 m, body 3.3 kg.
     Source: mit-biomimetics/Cheetah-Software, common/include/Dynamics/MiniCheetah.h (buildMiniCheetah):
       _bodyMass 3.3, _abadLinkLength 0.062, _hipLinkLength 0.209, _kneeLinkLength 0.175 (_maxLegLength 0.384),
       _abadLocation (0.19, 0.049, 0), _hipLocation (0, 0.062, 0), _kneeLocation (0, 0, -0.209);
       abad 0.54 kg, COM (0, 0.036, 0), I = [381 58 0.45; 58 560 0.95; 0.45 0.95 444] 1e-6 kg m^2;
       hip (thigh) 0.634 kg, COM (0, 0.016, -0.02), I = [1983 245 13; 245 2103 1.5; 13 1.5 408] 1e-6;
       knee (shank) 0.064 kg, COM (0, 0, -0.061), I = RY diag(6, 248, 245) RY' 1e-6 = diag(245, 248, 6) 1e-6;
       rotors 0.055 kg, I = diag(33, 33, 63) 1e-6 about their spin axis; the knee rotor sits in the thigh at
       the hip axis (_kneeRotorLocation (0, 0, 0)), the hip rotor in the abad link (_hipRotorLocation (0, 0.04, 0)).
     Some forks of that repository use a 0.195 m shank (_kneeLinkLength 0.195, _kneeLinkY_offset 0.004,
     _maxLegLength 0.409); this file keeps the upstream 0.175 m. The file gives no foot mass.
     The rotors appear with their own mass and inertia only: seareq's chain has no reflected (geared) rotor
     inertia. The leg, from the body down: joints hip and knee, the contact point at the origin
     of the link foot; the body's mass is the config's body_mass_kg. -->
<robot name="mini_cheetah_front_left_leg">
  <link name="body">
    <inertial><origin xyz="0 0 0"/><mass value="3.3"/>
      <inertia ixx="0.011253" ixy="0" ixz="0" iyy="0.036203" iyz="0" izz="0.042673"/></inertial>
  </link>
  <joint name="abad" type="revolute">
    <parent link="body"/><child link="abad_link"/>
    <origin xyz="0.19 0.049 0"/><axis xyz="1 0 0"/><limit lower="-1.6" upper="1.6" effort="18" velocity="40"/>
  </joint>
  <link name="abad_link">
    <inertial><origin xyz="0 0.036 0"/><mass value="0.54"/>
      <inertia ixx="0.000381" ixy="0.000058" ixz="0.00000045" iyy="0.000560" iyz="0.00000095" izz="0.000444"/></inertial>
  </link>
  <joint name="hip_rotor_mount" type="fixed">
    <parent link="abad_link"/><child link="hip_rotor"/><origin xyz="0 0.04 0"/>
  </joint>
  <link name="hip_rotor">
    <inertial><origin xyz="0 0 0"/><mass value="0.055"/>
      <inertia ixx="0.000033" ixy="0" ixz="0" iyy="0.000063" iyz="0" izz="0.000033"/></inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="abad_link"/><child link="thigh"/>
    <origin xyz="0 0.062 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="18" velocity="40"/>
  </joint>
  <link name="thigh">
    <inertial><origin xyz="0 0.016 -0.02"/><mass value="0.634"/>
      <inertia ixx="0.001983" ixy="0.000245" ixz="0.000013" iyy="0.002103" iyz="0.0000015" izz="0.000408"/></inertial>
  </link>
  <joint name="knee_rotor_mount" type="fixed">
    <parent link="thigh"/><child link="knee_rotor"/><origin xyz="0 0 0"/>
  </joint>
  <link name="knee_rotor">
    <inertial><origin xyz="0 0 0"/><mass value="0.055"/>
      <inertia ixx="0.000033" ixy="0" ixz="0" iyy="0.000063" iyz="0" izz="0.000033"/></inertial>
  </link>
  <joint name="knee" type="revolute">
    <parent link="thigh"/><child link="shank"/>
    <origin xyz="0 0 -0.209"/><axis xyz="0 1 0"/><limit lower="-2.8" upper="2.8" effort="26" velocity="26"/>
  </joint>
  <link name="shank">
    <inertial><origin xyz="0 0 -0.061"/><mass value="0.064"/>
      <inertia ixx="0.000245" ixy="0" ixz="0" iyy="0.000248" iyz="0" izz="0.000006"/></inertial>
  </link>
  <joint name="foot_mount" type="fixed">
    <parent link="shank"/><child link="foot"/><origin xyz="0 0 -0.175"/>
  </joint>
  <link name="foot"/>
</robot>
