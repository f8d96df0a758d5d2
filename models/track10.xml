<mujoco model="lsan_track10">
  <compiler angle="radian"/>

  <option integrator="implicitfast" cone="elliptic" solver="CG"/>

  <size nkey="1"/>

  <statistic extent="20" center="10 1 0.5"/>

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
    <geom name="wall_2" class="wall" size="1.1 0.05 0.85" pos="1 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="1 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_3" class="wall" size="1.1 0.05 0.85" pos="3 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="3 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_4" class="wall" size="1.1 0.05 0.85" pos="3 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="3 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_5" class="wall" size="1.1 0.05 0.85" pos="5 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="5 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_6" class="wall" size="1.1 0.05 0.85" pos="5 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="5 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_7" class="wall" size="1.1 0.05 0.85" pos="7 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="7 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_8" class="wall" size="1.1 0.05 0.85" pos="7 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="7 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_9" class="wall" size="1.1 0.05 0.85" pos="9 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="9 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_10" class="wall" size="1.1 0.05 0.85" pos="9 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="9 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_11" class="wall" size="1.1 0.05 0.85" pos="11 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="11 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_12" class="wall" size="1.1 0.05 0.85" pos="11 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="11 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_13" class="wall" size="1.1 0.05 0.85" pos="13 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="13 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_14" class="wall" size="1.1 0.05 0.85" pos="13 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="13 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_15" class="wall" size="1.1 0.05 0.85" pos="15 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="15 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_16" class="wall" size="1.1 0.05 0.85" pos="15 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="15 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_17" class="wall" size="1.1 0.05 0.85" pos="17 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="17 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_18" class="wall" size="1.1 0.05 0.85" pos="17 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="17 2.05 0.55" type="box" material="wall"/>
    <geom name="wall_19" class="wall" size="0.05 1.1 0.85" pos="20.05 1 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.05 1.1 0.85" pos="20.05 1 0.55" type="box" material="wall"/>
    <geom name="wall_20" class="wall" size="1.1 0.05 0.85" pos="19 -0.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="19 -0.05 0.55" type="box" material="wall"/>
    <geom name="wall_21" class="wall" size="1.1 0.05 0.85" pos="19 2.05 0.55" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="1.1 0.05 0.85" pos="19 2.05 0.55" type="box" material="wall"/>
    <light name="sun" pos="10 1 60" type="directional"/>
    <body name="tip_0_0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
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
      <joint name="slide_0_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_1_0" pos="2 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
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
      <joint name="slide_1_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_2_0" pos="4 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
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
      <joint name="slide_2_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_3_0" pos="6 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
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
      <joint name="slide_3_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_4_0" pos="8 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_4_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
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
      <joint name="slide_4_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_5_0" pos="10 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_5_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_5_0" axis="0 1 0"/>
        <joint name="roll_5_0" axis="1 0 0"/>
        <geom name="cell_5_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_5_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_5_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_5_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_5_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_5_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_5_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_5_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_5_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_5_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_5_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_5_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_5_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_5_1" pos="10 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_5_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_6_0" pos="12 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_6_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_6_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_6_0" axis="0 1 0"/>
        <joint name="roll_6_0" axis="1 0 0"/>
        <geom name="cell_6_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_6_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_6_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_6_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_6_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_6_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_6_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_6_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_6_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_6_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_6_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_6_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_6_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_6_1" pos="12 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_6_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_7_0" pos="14 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_7_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_7_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_7_0" axis="0 1 0"/>
        <joint name="roll_7_0" axis="1 0 0"/>
        <geom name="cell_7_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_7_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_7_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_7_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_7_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_7_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_7_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_7_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_7_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_7_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_7_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_7_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_7_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_7_1" pos="14 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_7_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_8_0" pos="16 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_8_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_8_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_8_0" axis="0 1 0"/>
        <joint name="roll_8_0" axis="1 0 0"/>
        <geom name="cell_8_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_8_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_8_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_8_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_8_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_8_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_8_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_8_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_8_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_8_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_8_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_8_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_8_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_8_1" pos="16 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_8_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_9_0" pos="18 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_9_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_9_0">
        <inertial pos="1 1 -0.01" mass="2.8" diaginertia="0.933427 0.933427 1.86667"/>
        <joint name="pitch_9_0" axis="0 1 0"/>
        <joint name="roll_9_0" axis="1 0 0"/>
        <geom name="cell_9_0" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 0.564017 -0.01" type="box"/>
        <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 0.564017 -0.01002" type="box" material="panel"/>
        <body name="shoe_9_0_1" pos="2 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_9_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_9_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_9_0_1" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 0.564017 -0.01004" type="box" material="panel"/>
        </body>
        <body name="shoe_9_0_2" pos="2 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_9_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_9_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_9_0_2" class="panel" size="0.564017 0.564017 0.01" pos="-0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="-0.564017 -0.564017 -0.01006" type="box" material="panel"/>
        </body>
        <body name="shoe_9_0_3" pos="0 2 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_9_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_9_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_9_0_3" class="panel" size="0.564017 0.564017 0.01" pos="0.564017 -0.564017 -0.01" type="box"/>
          <geom class="visual" size="0.564017 0.564017 0.0099" pos="0.564017 -0.564017 -0.01008" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_9_1" pos="18 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_9_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_10_0" pos="20 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_10_0" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_10_1" pos="20 2 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_10_1" type="slide" range="0 1" armature="6.01157" damping="1502.89"/>
      <geom class="visual" size="0.02 0.54" pos="0 0 -0.56" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="obj_0" pos="1 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_0" type="free" damping="0.1"/>
      <body name="obj_0_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_0_spin" type="ball"/>
        <geom name="obj_0" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_1" pos="3 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_1" type="free" damping="0.1"/>
      <body name="obj_1_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_1_spin" type="ball"/>
        <geom name="obj_1" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_2" pos="5 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_2" type="free" damping="0.1"/>
      <body name="obj_2_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_2_spin" type="ball"/>
        <geom name="obj_2" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_3" pos="7 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_3" type="free" damping="0.1"/>
      <body name="obj_3_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_3_spin" type="ball"/>
        <geom name="obj_3" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_4" pos="9 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_4" type="free" damping="0.1"/>
      <body name="obj_4_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_4_spin" type="ball"/>
        <geom name="obj_4" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_5" pos="11 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_5" type="free" damping="0.1"/>
      <body name="obj_5_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_5_spin" type="ball"/>
        <geom name="obj_5" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_6" pos="13 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_6" type="free" damping="0.1"/>
      <body name="obj_6_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_6_spin" type="ball"/>
        <geom name="obj_6" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_7" pos="15 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_7" type="free" damping="0.1"/>
      <body name="obj_7_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_7_spin" type="ball"/>
        <geom name="obj_7" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_8" pos="17 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_8" type="free" damping="0.1"/>
      <body name="obj_8_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_8_spin" type="ball"/>
        <geom name="obj_8" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
    <body name="obj_9" pos="19 1 0.1">
      <inertial pos="0 0 0" mass="0.999" diaginertia="4e-06 4e-06 4e-06"/>
      <joint name="obj_9" type="free" damping="0.1"/>
      <body name="obj_9_shell">
        <inertial pos="0 0 0" mass="0.001" diaginertia="0.004 0.004 0.004"/>
        <joint name="obj_9_spin" type="ball"/>
        <geom name="obj_9" class="object" size="0.1" friction="0.02 0 0" material="object"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <connect name="corner_0_0_1" body1="shoe_0_0_1" body2="tip_1_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_0_2" body1="shoe_0_0_2" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_0_3" body1="shoe_0_0_3" body2="tip_0_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_1" body1="shoe_1_0_1" body2="tip_2_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_2" body1="shoe_1_0_2" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_3" body1="shoe_1_0_3" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_1" body1="shoe_2_0_1" body2="tip_3_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_2" body1="shoe_2_0_2" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_0_3" body1="shoe_2_0_3" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_1" body1="shoe_3_0_1" body2="tip_4_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_2" body1="shoe_3_0_2" body2="tip_4_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_3_0_3" body1="shoe_3_0_3" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_1" body1="shoe_4_0_1" body2="tip_5_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_2" body1="shoe_4_0_2" body2="tip_5_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_4_0_3" body1="shoe_4_0_3" body2="tip_4_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_5_0_1" body1="shoe_5_0_1" body2="tip_6_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_5_0_2" body1="shoe_5_0_2" body2="tip_6_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_5_0_3" body1="shoe_5_0_3" body2="tip_5_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_6_0_1" body1="shoe_6_0_1" body2="tip_7_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_6_0_2" body1="shoe_6_0_2" body2="tip_7_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_6_0_3" body1="shoe_6_0_3" body2="tip_6_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_7_0_1" body1="shoe_7_0_1" body2="tip_8_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_7_0_2" body1="shoe_7_0_2" body2="tip_8_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_7_0_3" body1="shoe_7_0_3" body2="tip_7_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_8_0_1" body1="shoe_8_0_1" body2="tip_9_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_8_0_2" body1="shoe_8_0_2" body2="tip_9_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_8_0_3" body1="shoe_8_0_3" body2="tip_8_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_9_0_1" body1="shoe_9_0_1" body2="tip_10_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_9_0_2" body1="shoe_9_0_2" body2="tip_10_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_9_0_3" body1="shoe_9_0_3" body2="tip_9_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
  </equality>

  <actuator>
    <general name="act_0_0" joint="slide_0_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_0_1" joint="slide_0_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_1_0" joint="slide_1_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_1_1" joint="slide_1_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_2_0" joint="slide_2_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_2_1" joint="slide_2_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_3_0" joint="slide_3_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_3_1" joint="slide_3_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_4_0" joint="slide_4_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_4_1" joint="slide_4_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_5_0" joint="slide_5_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_5_1" joint="slide_5_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_6_0" joint="slide_6_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_6_1" joint="slide_6_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_7_0" joint="slide_7_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_7_1" joint="slide_7_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_8_0" joint="slide_8_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_8_1" joint="slide_8_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_9_0" joint="slide_9_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_9_1" joint="slide_9_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_10_0" joint="slide_10_0" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
    <general name="act_10_1" joint="slide_10_1" ctrlrange="0 1" ctrllimited="true" forcelimited="true" forcerange="-375723 375723" dyntype="filterexact" dynprm="0.447524" actearly="true" input="pos" biastype="affine" gainprm="375723" biasprm="0 -375723"/>
  </actuator>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
