<?xml version="1.0"?>
<!-- A parallel-jaw gripper: palm box (face at z = 0) and two 0.08 m jaws that slide
     toward each other along the palm y axis; the right jaw mimics the left one.
     Maximum opening between the pads 0.11 m; fully closed 2 mm. -->
<robot name="parallel_jaw">
  <link name="palm">
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.04 0.15 0.04"/></geometry>
    </collision>
  </link>
  <link name="jaw_left">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.08"/></geometry>
    </collision>
  </link>
  <joint name="jaw_left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_left"/>
    <origin xyz="0 0.06 0.04" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.054" effort="50" velocity="0.1"/>
  </joint>
  <link name="jaw_right">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.08"/></geometry>
    </collision>
  </link>
  <joint name="jaw_right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_right"/>
    <origin xyz="0 -0.06 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.054" effort="50" velocity="0.1"/>
    <mimic joint="jaw_left_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
