<mujoco model="lsan_paper_s56">
  <compiler angle="radian"/>

  <option integrator="implicitfast" cone="elliptic" solver="CG"/>

  <size nkey="1"/>

  <statistic extent="12" center="5 6 0.5"/>

  <default>
    <geom contype="0" conaffinity="0"/>
    <default class="visual">
      <geom group="2" density="0"/>
    </default>
    <default class="collision">
      <geom conaffinity="1" group="3" density="0"/>
      <default class="object">
        <geom contype="1" group="1" priority="1"/>
      </default>
      <default class="wall">
        <geom condim="1" priority="2" friction="0 0 0"/>
      </default>
      <default class="panel">
        <geom friction="0 0 0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="panel" rgba="0.85 0.85 0.8 1"/>
    <material name="rod" rgba="0.3 0.3 0.35 1"/>
    <material name="wall" rgba="0.6 0.4 0.3 0.3"/>
    <material name="object" rgba="0.9 0.3 0.1 1"/>
  </asset>

  <worldbody>
    <geom name="wall_0" class="wall" size="0.05 1.1 0.85" pos="-0.05 1 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 1 0.55" type="box" material="wall"/>
    <geom name="wall_1" class="wall" size="1.1 0.05 0.85" pos="1 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="1 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_2" class="wall" size="0.05 1.1 0.85" pos="-0.05 3 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 3 0.55" type="box" material="wall"/>
    <geom name="wall_3" class="wall" size="0.05 1.1 0.85" pos="-0.05 5 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 5 0.55" type="box" material="wall"/>
    <geom name="wall_4" class="wall" size="0.05 1.1 0.85" pos="-0.05 7 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 7 0.55" type="box" material="wall"/>
    <geom name="wall_5" class="wall" size="0.05 1.1 0.85" pos="-0.05 9 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 9 0.55" type="box" material="wall"/>
    <geom name="wall_6" class="wall" size="0.05 1.1 0.85" pos="-0.05 11 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="-0.05 11 0.55" type="box" material="wall"/>
    <geom name="wall_7" class="wall" size="1.1 0.05 0.85" pos="1 12.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="1 12.05 0.55" type="box" material="wall"/>
    <geom name="wall_8" class="wall" size="1.1 0.05 0.85" pos="3 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="3 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_9" class="wall" size="1.1 0.05 0.85" pos="3 12.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="3 12.05 0.55" type="box" material="wall"/>
    <geom name="wall_10" class="wall" size="1.1 0.05 0.85" pos="5 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="5 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_11" class="wall" size="1.1 0.05 0.85" pos="5 12.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="5 12.05 0.55" type="box" material="wall"/>
    <geom name="wall_12" class="wall" size="1.1 0.05 0.85" pos="7 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="7 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_13" class="wall" size="1.1 0.05 0.85" pos="7 12.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="7 12.05 0.55" type="box" material="wall"/>
    <geom name="wall_14" class="wall" size="0.05 1.1 0.85" pos="10.05 1 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 1 0.55" type="box" material="wall"/>
    <geom name="wall_15" class="wall" size="1.1 0.05 0.85" pos="9 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="9 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_16" class="wall" size="0.05 1.1 0.85" pos="10.05 3 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 3 0.55" type="box" material="wall"/>
    <geom name="wall_17" class="wall" size="0.05 1.1 0.85" pos="10.05 5 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 5 0.55" type="box" material="wall"/>
    <geom name="wall_18" class="wall" size="0.05 1.1 0.85" pos="10.05 7 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 7 0.55" type="box" material="wall"/>
    <geom name="wall_19" class="wall" size="0.05 1.1 0.85" pos="10.05 9 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 9 0.55" type="box" material="wall"/>
    <geom name="wall_20" class="wall" size="0.05 1.1 0.85" pos="10.05 11 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="10.05 11 0.55" type="box" material="wall"/>
    <geom name="wall_21" class="wall" size="1.1 0.05 0.85" pos="9 12.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="9 12.05 0.55" type="box" material="wall"/>
    <light name="sun" pos="5 6 36" type="directional"/>
    <body name="tip_0_0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_0" axis="0 1 0"/>
        <joint name="roll_0_0" axis="1 0 0"/>
        <geom name="cell_0_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_1" pos="0 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_1">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_1" axis="0 1 0"/>
        <joint name="roll_0_1" axis="1 0 0"/>
        <geom name="cell_0_1" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_1_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_1_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_1_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_2" pos="0 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_2">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_2" axis="0 1 0"/>
        <joint name="roll_0_2" axis="1 0 0"/>
        <geom name="cell_0_2" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_2_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_2_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_2_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_2_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_2_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_2_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_2_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_2_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_2_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_2_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_2_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_3" pos="0 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_3">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_3" axis="0 1 0"/>
        <joint name="roll_0_3" axis="1 0 0"/>
        <geom name="cell_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_3_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_3_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_3_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_3_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_3_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_3_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_3_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_3_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_3_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_3_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_3_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_4" pos="0 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_4">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_4" axis="0 1 0"/>
        <joint name="roll_0_4" axis="1 0 0"/>
        <geom name="cell_0_4" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_4_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_4_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_4_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_4_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_4_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_4_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_4_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_4_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_4_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_4_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_4_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_5" pos="0 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_5">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_0_5" axis="0 1 0"/>
        <joint name="roll_0_5" axis="1 0 0"/>
        <geom name="cell_0_5" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_0_5_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_5_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_5_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_5_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_0_5_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_5_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_5_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_5_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_0_5_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_5_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_5_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_5_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_6" pos="0 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_1_0" pos="2 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_0" axis="0 1 0"/>
        <joint name="roll_1_0" axis="1 0 0"/>
        <geom name="cell_1_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_1" pos="2 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_1">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_1" axis="0 1 0"/>
        <joint name="roll_1_1" axis="1 0 0"/>
        <geom name="cell_1_1" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_1_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_1_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_1_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_2" pos="2 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_2">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_2" axis="0 1 0"/>
        <joint name="roll_1_2" axis="1 0 0"/>
        <geom name="cell_1_2" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_2_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_2_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_2_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_2_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_2_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_2_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_2_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_2_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_2_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_2_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_2_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_3" pos="2 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_3">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_3" axis="0 1 0"/>
        <joint name="roll_1_3" axis="1 0 0"/>
        <geom name="cell_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_3_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_3_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_3_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_3_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_3_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_3_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_3_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_3_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_3_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_3_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_3_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_4" pos="2 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_4">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_4" axis="0 1 0"/>
        <joint name="roll_1_4" axis="1 0 0"/>
        <geom name="cell_1_4" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_4_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_4_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_4_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_4_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_4_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_4_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_4_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_4_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_4_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_4_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_4_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_5" pos="2 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_5">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_1_5" axis="0 1 0"/>
        <joint name="roll_1_5" axis="1 0 0"/>
        <geom name="cell_1_5" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_1_5_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_5_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_5_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_5_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_1_5_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_5_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_5_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_5_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_1_5_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_5_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_5_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_5_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_6" pos="2 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_2_0" pos="4 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_0" axis="0 1 0"/>
        <joint name="roll_2_0" axis="1 0 0"/>
        <geom name="cell_2_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_1" pos="4 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_1">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_1" axis="0 1 0"/>
        <joint name="roll_2_1" axis="1 0 0"/>
        <geom name="cell_2_1" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_1_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_1_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_1_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_2" pos="4 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_2">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_2" axis="0 1 0"/>
        <joint name="roll_2_2" axis="1 0 0"/>
        <geom name="cell_2_2" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_2_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_2_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_2_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_2_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_2_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_2_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_2_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_2_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_2_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_2_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_2_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_3" pos="4 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_3">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_3" axis="0 1 0"/>
        <joint name="roll_2_3" axis="1 0 0"/>
        <geom name="cell_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_3_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_3_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_3_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_3_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_3_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_3_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_3_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_3_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_3_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_3_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_3_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_4" pos="4 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_4">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_4" axis="0 1 0"/>
        <joint name="roll_2_4" axis="1 0 0"/>
        <geom name="cell_2_4" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_4_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_4_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_4_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_4_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_4_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_4_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_4_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_4_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_4_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_4_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_4_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_5" pos="4 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_5">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_2_5" axis="0 1 0"/>
        <joint name="roll_2_5" axis="1 0 0"/>
        <geom name="cell_2_5" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_2_5_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_5_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_5_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_5_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_2_5_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_5_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_5_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_5_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_2_5_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_5_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_5_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_5_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_6" pos="4 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_3_0" pos="6 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_0" axis="0 1 0"/>
        <joint name="roll_3_0" axis="1 0 0"/>
        <geom name="cell_3_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_1" pos="6 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_1">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_1" axis="0 1 0"/>
        <joint name="roll_3_1" axis="1 0 0"/>
        <geom name="cell_3_1" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_1_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_1_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_1_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_1_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_1_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_2" pos="6 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_2">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_2" axis="0 1 0"/>
        <joint name="roll_3_2" axis="1 0 0"/>
        <geom name="cell_3_2" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_2_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_2_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_2_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_2_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_2_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_2_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_2_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_2_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_2_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_2_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_2_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_3" pos="6 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_3">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_3" axis="0 1 0"/>
        <joint name="roll_3_3" axis="1 0 0"/>
        <geom name="cell_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_3_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_3_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_3_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_3_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_3_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_3_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_3_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_3_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_3_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_3_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_3_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_4" pos="6 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_4">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_4" axis="0 1 0"/>
        <joint name="roll_3_4" axis="1 0 0"/>
        <geom name="cell_3_4" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_4_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_4_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_4_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_4_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_4_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_4_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_4_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_4_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_4_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_4_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_4_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_5" pos="6 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_3_5">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_3_5" axis="0 1 0"/>
        <joint name="roll_3_5" axis="1 0 0"/>
        <geom name="cell_3_5" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_3_5_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_5_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_5_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_5_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_3_5_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_5_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_5_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_5_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_3_5_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_3_5_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_3_5_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_3_5_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_3_6" pos="6 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_4_0" pos="8 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_0" axis="0 1 0"/>
        <joint name="roll_4_0" axis="1 0 0"/>
        <geom name="cell_4_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_1" pos="8 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_1">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_1" axis="0 1 0"/>
        <joint name="roll_4_1" axis="1 0 0"/>
        <geom name="cell_4_1" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_1_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_1_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_1_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_1_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_1_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_1_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_2" pos="8 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_2">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_2" axis="0 1 0"/>
        <joint name="roll_4_2" axis="1 0 0"/>
        <geom name="cell_4_2" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_2_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_2_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_2_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_2_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_2_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_2_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_2_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_2_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_2_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_2_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_2_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_2_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_3" pos="8 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_3">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_3" axis="0 1 0"/>
        <joint name="roll_4_3" axis="1 0 0"/>
        <geom name="cell_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_3_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_3_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_3_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_3_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_3_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_3_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_3_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_3_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_3_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_3_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_3_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_3_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_4" pos="8 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_4">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_4" axis="0 1 0"/>
        <joint name="roll_4_4" axis="1 0 0"/>
        <geom name="cell_4_4" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_4_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_4_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_4_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_4_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_4_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_4_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_4_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_4_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_4_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_4_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_4_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_4_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_5" pos="8 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_4_5">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_4_5" axis="0 1 0"/>
        <joint name="roll_4_5" axis="1 0 0"/>
        <geom name="cell_4_5" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_4_5_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_5_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_5_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_5_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_4_5_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_5_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_5_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_5_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_4_5_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_4_5_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_4_5_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_4_5_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_4_6" pos="8 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_0" pos="10 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_0" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_1" pos="10 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_1" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_2" pos="10 4 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_2" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_3" pos="10 6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_3" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_4" pos="10 8 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_4" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_5" pos="10 10 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_5" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_6" pos="10 12 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_6" type="slide" range="0 1" armature="5.48837" damping="1372.09"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="obj_0" pos="9.63171 2.00548 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_0" type="free" damping="0.1"/>
      <body name="obj_0_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_0_spin" type="ball"/>
        <geom name="obj_0" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_1" pos="7.71481 2.06717 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_1" type="free" damping="0.1"/>
      <body name="obj_1_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_1_spin" type="ball"/>
        <geom name="obj_1" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_2" pos="5.45931 6.35131 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_2" type="free" damping="0.1"/>
      <body name="obj_2_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_2_spin" type="ball"/>
        <geom name="obj_2" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_3" pos="3.72636 5.08292 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_3" type="free" damping="0.1"/>
      <body name="obj_3_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_3_spin" type="ball"/>
        <geom name="obj_3" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_4" pos="2.59942 6.84537 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_4" type="free" damping="0.1"/>
      <body name="obj_4_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_4_spin" type="ball"/>
        <geom name="obj_4" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_5" pos="4.47874 1.75297 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_5" type="free" damping="0.1"/>
      <body name="obj_5_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_5_spin" type="ball"/>
        <geom name="obj_5" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_6" pos="1.34125 5.29438 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_6" type="free" damping="0.1"/>
      <body name="obj_6_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_6_spin" type="ball"/>
        <geom name="obj_6" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_7" pos="1.23077 0.767355 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_7" type="free" damping="0.1"/>
      <body name="obj_7_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_7_spin" type="ball"/>
        <geom name="obj_7" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_8" pos="6.11714 10.6722 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_8" type="free" damping="0.1"/>
      <body name="obj_8_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_8_spin" type="ball"/>
        <geom name="obj_8" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_9" pos="9.37108 1.30092 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_9" type="free" damping="0.1"/>
      <body name="obj_9_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_9_spin" type="ball"/>
        <geom name="obj_9" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_10" pos="7.37689 2.77784 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_10" type="free" damping="0.1"/>
      <body name="obj_10_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_10_spin" type="ball"/>
        <geom name="obj_10" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_11" pos="8.27019 7.44298 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_11" type="free" damping="0.1"/>
      <body name="obj_11_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_11_spin" type="ball"/>
        <geom name="obj_11" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_12" pos="5.05071 6.62048 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_12" type="free" damping="0.1"/>
      <body name="obj_12_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_12_spin" type="ball"/>
        <geom name="obj_12" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_13" pos="6.97167 1.77898 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_13" type="free" damping="0.1"/>
      <body name="obj_13_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_13_spin" type="ball"/>
        <geom name="obj_13" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_14" pos="9.86809 10.7156 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_14" type="free" damping="0.1"/>
      <body name="obj_14_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_14_spin" type="ball"/>
        <geom name="obj_14" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_15" pos="7.14306 6.64374 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_15" type="free" damping="0.1"/>
      <body name="obj_15_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_15_spin" type="ball"/>
        <geom name="obj_15" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_16" pos="7.1886 0.675822 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_16" type="free" damping="0.1"/>
      <body name="obj_16_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_16_spin" type="ball"/>
        <geom name="obj_16" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_17" pos="4.78324 9.78055 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_17" type="free" damping="0.1"/>
      <body name="obj_17_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_17_spin" type="ball"/>
        <geom name="obj_17" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_18" pos="4.45432 9.24637 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_18" type="free" damping="0.1"/>
      <body name="obj_18_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_18_spin" type="ball"/>
        <geom name="obj_18" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_19" pos="8.16803 9.66529 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_19" type="free" damping="0.1"/>
      <body name="obj_19_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_19_spin" type="ball"/>
        <geom name="obj_19" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <connect name="corner_0_0_1" body1="shoe_0_0_1" body2="tip_1_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_0_2" body1="shoe_0_0_2" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_0_3" body1="shoe_0_0_3" body2="tip_0_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_1_1" body1="shoe_0_1_1" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_1_2" body1="shoe_0_1_2" body2="tip_1_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_1_3" body1="shoe_0_1_3" body2="tip_0_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_2_1" body1="shoe_0_2_1" body2="tip_1_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_2_2" body1="shoe_0_2_2" body2="tip_1_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_2_3" body1="shoe_0_2_3" body2="tip_0_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_3_1" body1="shoe_0_3_1" body2="tip_1_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_3_2" body1="shoe_0_3_2" body2="tip_1_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_3_3" body1="shoe_0_3_3" body2="tip_0_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_4_1" body1="shoe_0_4_1" body2="tip_1_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_4_2" body1="shoe_0_4_2" body2="tip_1_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_4_3" body1="shoe_0_4_3" body2="tip_0_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_5_1" body1="shoe_0_5_1" body2="tip_1_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_5_2" body1="shoe_0_5_2" body2="tip_1_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_5_3" body1="shoe_0_5_3" body2="tip_0_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_1" body1="shoe_1_0_1" body2="tip_2_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_2" body1="shoe_1_0_2" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_3" body1="shoe_1_0_3" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_1" body1="shoe_1_1_1" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_2" body1="shoe_1_1_2" body2="tip_2_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_3" body1="shoe_1_1_3" body2="tip_1_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_2_1" body1="shoe_1_2_1" body2="tip_2_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_2_2" body1="shoe_1_2_2" body2="tip_2_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_2_3" body1="shoe_1_2_3" body2="tip_1_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_3_1" body1="shoe_1_3_1" body2="tip_2_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_3_2" body1="shoe_1_3_2" body2="tip_2_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_3_3" body1="shoe_1_3_3" body2="tip_1_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_4_1" body1="shoe_1_4_1" body2="tip_2_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_4_2" body1="shoe_1_4_2" body2="tip_2_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_4_3" body1="shoe_1_4_3" body2="tip_1_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_5_1" body1="shoe_1_5_1" body2="tip_2_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_5_2" body1="shoe_1_5_2" body2="tip_2_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_5_3" body1="shoe_1_5_3" body2="tip_1_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_1" body1="shoe_2_0_1" body2="tip_3_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_2" body1="shoe_2_0_2" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_3" body1="shoe_2_0_3" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_1" body1="shoe_2_1_1" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_2" body1="shoe_2_1_2" body2="tip_3_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_3" body1="shoe_2_1_3" body2="tip_2_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_2_1" body1="shoe_2_2_1" body2="tip_3_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_2_2" body1="shoe_2_2_2" body2="tip_3_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_2_3" body1="shoe_2_2_3" body2="tip_2_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_3_1" body1="shoe_2_3_1" body2="tip_3_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_3_2" body1="shoe_2_3_2" body2="tip_3_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_3_3" body1="shoe_2_3_3" body2="tip_2_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_4_1" body1="shoe_2_4_1" body2="tip_3_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_4_2" body1="shoe_2_4_2" body2="tip_3_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_4_3" body1="shoe_2_4_3" body2="tip_2_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_5_1" body1="shoe_2_5_1" body2="tip_3_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_5_2" body1="shoe_2_5_2" body2="tip_3_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_5_3" body1="shoe_2_5_3" body2="tip_2_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_1" body1="shoe_3_0_1" body2="tip_4_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_2" body1="shoe_3_0_2" body2="tip_4_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_3" body1="shoe_3_0_3" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_1_1" body1="shoe_3_1_1" body2="tip_4_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_1_2" body1="shoe_3_1_2" body2="tip_4_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_1_3" body1="shoe_3_1_3" body2="tip_3_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_2_1" body1="shoe_3_2_1" body2="tip_4_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_2_2" body1="shoe_3_2_2" body2="tip_4_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_2_3" body1="shoe_3_2_3" body2="tip_3_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_3_1" body1="shoe_3_3_1" body2="tip_4_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_3_2" body1="shoe_3_3_2" body2="tip_4_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_3_3" body1="shoe_3_3_3" body2="tip_3_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_4_1" body1="shoe_3_4_1" body2="tip_4_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_4_2" body1="shoe_3_4_2" body2="tip_4_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_4_3" body1="shoe_3_4_3" body2="tip_3_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_5_1" body1="shoe_3_5_1" body2="tip_4_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_5_2" body1="shoe_3_5_2" body2="tip_4_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_5_3" body1="shoe_3_5_3" body2="tip_3_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_1" body1="shoe_4_0_1" body2="tip_5_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_2" body1="shoe_4_0_2" body2="tip_5_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_3" body1="shoe_4_0_3" body2="tip_4_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_1_1" body1="shoe_4_1_1" body2="tip_5_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_1_2" body1="shoe_4_1_2" body2="tip_5_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_1_3" body1="shoe_4_1_3" body2="tip_4_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_2_1" body1="shoe_4_2_1" body2="tip_5_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_2_2" body1="shoe_4_2_2" body2="tip_5_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_2_3" body1="shoe_4_2_3" body2="tip_4_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_3_1" body1="shoe_4_3_1" body2="tip_5_3" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_3_2" body1="shoe_4_3_2" body2="tip_5_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_3_3" body1="shoe_4_3_3" body2="tip_4_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_4_1" body1="shoe_4_4_1" body2="tip_5_4" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_4_2" body1="shoe_4_4_2" body2="tip_5_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_4_3" body1="shoe_4_4_3" body2="tip_4_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_5_1" body1="shoe_4_5_1" body2="tip_5_5" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_5_2" body1="shoe_4_5_2" body2="tip_5_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_5_3" body1="shoe_4_5_3" body2="tip_4_6" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
  </equality>

  <actuator>
    <general name="act_0_0" joint="slide_0_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_1" joint="slide_0_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_2" joint="slide_0_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_3" joint="slide_0_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_4" joint="slide_0_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_5" joint="slide_0_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_0_6" joint="slide_0_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_0" joint="slide_1_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_1" joint="slide_1_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_2" joint="slide_1_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_3" joint="slide_1_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_4" joint="slide_1_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_5" joint="slide_1_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_1_6" joint="slide_1_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_0" joint="slide_2_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_1" joint="slide_2_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_2" joint="slide_2_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_3" joint="slide_2_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_4" joint="slide_2_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_5" joint="slide_2_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_2_6" joint="slide_2_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_0" joint="slide_3_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_1" joint="slide_3_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_2" joint="slide_3_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_3" joint="slide_3_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_4" joint="slide_3_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_5" joint="slide_3_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_3_6" joint="slide_3_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_0" joint="slide_4_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_1" joint="slide_4_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_2" joint="slide_4_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_3" joint="slide_4_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_4" joint="slide_4_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_5" joint="slide_4_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_4_6" joint="slide_4_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_0" joint="slide_5_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_1" joint="slide_5_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_2" joint="slide_5_2" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_3" joint="slide_5_3" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_4" joint="slide_5_4" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_5" joint="slide_5_5" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
    <general name="act_5_6" joint="slide_5_6" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-343023 343023" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="343023" biasprm="0 -343023"/>
  </actuator>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
