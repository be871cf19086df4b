<?xml version="1.0"?>
<!-- A three-link Reach: L = (0.7, 1.3, 0.5) m, base at the origin, three revolute joints about +z.
     The oracle for the three-link case of tests/jacobian_oracles.rs::jacobian_vs_k_crate (loaded with the k crate). -->
<robot name="reach3">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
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
    <origin xyz="0.7 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>

  <joint name="tip" type="fixed">
    <parent link="link3"/>
    <child link="tip_link"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
