<?xml version="1.0"?>
<!-- Choset's Reach (§3.8, Example 3.8.1): L1 = L2 = 1 m, base at the origin, two revolute joints about +z.
     The oracle for tests/jacobian_oracles.rs::jacobian_vs_k_crate (loaded with the k crate). -->
<robot name="reach">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="tip_link"/>

  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>

  <joint name="tip" type="fixed">
    <parent link="link2"/>
    <child link="tip_link"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
