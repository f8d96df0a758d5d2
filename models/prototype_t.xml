<mujoco model="lsan_prototype_t">
  <compiler angle="radian"/>

  <option integrator="implicitfast" cone="elliptic" solver="CG"/>

  <size nkey="1"/>

  <statistic extent="0.9" center="0.45 0.3 0.05"/>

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
    <mesh name="half_sphere" vertex="0 0 0.04 0.04 0 0 0.0369552 0.0153073 0 0.0282843 0.0282843 0 0.0153073 0.0369552 0 0 0.04 0 -0.0153073 0.0369552 0 -0.0282843 0.0282843 0 -0.0369552 0.0153073 0 -0.04 0 0 -0.0369552 -0.0153073 0 -0.0282843 -0.0282843 0 -0.0153073 -0.0369552 0 0 -0.04 0 0.0153073 -0.0369552 0 0.0282843 -0.0282843 0 0.0369552 -0.0153073 0 0.038637 0 0.0103528 0.035696 0.0147858 0.0103528 0.0273205 0.0273205 0.0103528 0.0147858 0.035696 0.0103528 0 0.038637 0.0103528 -0.0147858 0.035696 0.0103528 -0.0273205 0.0273205 0.0103528 -0.035696 0.0147858 0.0103528 -0.038637 0 0.0103528 -0.035696 -0.0147858 0.0103528 -0.0273205 -0.0273205 0.0103528 -0.0147858 -0.035696 0.0103528 0 -0.038637 0.0103528 0.0147858 -0.035696 0.0103528 0.0273205 -0.0273205 0.0103528 0.035696 -0.0147858 0.0103528 0.034641 0 0.02 0.0320041 0.0132565 0.02 0.0244949 0.0244949 0.02 0.0132565 0.0320041 0.02 0 0.034641 0.02 -0.0132565 0.0320041 0.02 -0.0244949 0.0244949 0.02 -0.0320041 0.0132565 0.02 -0.034641 0 0.02 -0.0320041 -0.0132565 0.02 -0.0244949 -0.0244949 0.02 -0.0132565 -0.0320041 0.02 0 -0.034641 0.02 0.0132565 -0.0320041 0.02 0.0244949 -0.0244949 0.02 0.0320041 -0.0132565 0.02 0.0282843 0 0.0282843 0.0261313 0.0108239 0.0282843 0.02 0.02 0.0282843 0.0108239 0.0261313 0.0282843 0 0.0282843 0.0282843 -0.0108239 0.0261313 0.0282843 -0.02 0.02 0.0282843 -0.0261313 0.0108239 0.0282843 -0.0282843 0 0.0282843 -0.0261313 -0.0108239 0.0282843 -0.02 -0.02 0.0282843 -0.0108239 -0.0261313 0.0282843 0 -0.0282843 0.0282843 0.0108239 -0.0261313 0.0282843 0.02 -0.02 0.0282843 0.0261313 -0.0108239 0.0282843 0.02 0 0.034641 0.0184776 0.00765367 0.034641 0.0141421 0.0141421 0.034641 0.00765367 0.0184776 0.034641 0 0.02 0.034641 -0.00765367 0.0184776 0.034641 -0.0141421 0.0141421 0.034641 -0.0184776 0.00765367 0.034641 -0.02 0 0.034641 -0.0184776 -0.00765367 0.034641 -0.0141421 -0.0141421 0.034641 -0.00765367 -0.0184776 0.034641 0 -0.02 0.034641 0.00765367 -0.0184776 0.034641 0.0141421 -0.0141421 0.034641 0.0184776 -0.00765367 0.034641 0.0103528 0 0.038637 0.00956471 0.00396183 0.038637 0.00732051 0.00732051 0.038637 0.00396183 0.00956471 0.038637 0 0.0103528 0.038637 -0.00396183 0.00956471 0.038637 -0.00732051 0.00732051 0.038637 -0.00956471 0.00396183 0.038637 -0.0103528 0 0.038637 -0.00956471 -0.00396183 0.038637 -0.00732051 -0.00732051 0.038637 -0.00396183 -0.00956471 0.038637 0 -0.0103528 0.038637 0.00396183 -0.00956471 0.038637 0.00732051 -0.00732051 0.038637 0.00956471 -0.00396183 0.038637"/>
  </asset>

  <worldbody>
    <geom name="wall_0" class="wall" size="0.0075 0.165 0.1475" pos="-0.0075 0.45 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.0075 0.165 0.1475" pos="-0.0075 0.45 0.1125" type="box" material="wall"/>
    <geom name="wall_1" class="wall" size="0.165 0.0075 0.1475" pos="0.15 0.2925 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.15 0.2925 0.1125" type="box" material="wall"/>
    <geom name="wall_2" class="wall" size="0.165 0.0075 0.1475" pos="0.15 0.6075 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.15 0.6075 0.1125" type="box" material="wall"/>
    <geom name="wall_3" class="wall" size="0.0075 0.165 0.1475" pos="0.2925 0.15 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.0075 0.165 0.1475" pos="0.2925 0.15 0.1125" type="box" material="wall"/>
    <geom name="wall_4" class="wall" size="0.0075 0.165 0.1475" pos="0.6075 0.15 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.0075 0.165 0.1475" pos="0.6075 0.15 0.1125" type="box" material="wall"/>
    <geom name="wall_5" class="wall" size="0.165 0.0075 0.1475" pos="0.45 -0.0075 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.45 -0.0075 0.1125" type="box" material="wall"/>
    <geom name="wall_6" class="wall" size="0.165 0.0075 0.1475" pos="0.45 0.6075 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.45 0.6075 0.1125" type="box" material="wall"/>
    <geom name="wall_7" class="wall" size="0.0075 0.165 0.1475" pos="0.9075 0.45 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.0075 0.165 0.1475" pos="0.9075 0.45 0.1125" type="box" material="wall"/>
    <geom name="wall_8" class="wall" size="0.165 0.0075 0.1475" pos="0.75 0.2925 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.75 0.2925 0.1125" type="box" material="wall"/>
    <geom name="wall_9" class="wall" size="0.165 0.0075 0.1475" pos="0.75 0.6075 0.1125" type="box" solref="-3947.84 0" solimp="0.99 0.99"/>
    <geom class="visual" size="0.165 0.0075 0.1475" pos="0.75 0.6075 0.1125" type="box" material="wall"/>
    <light name="sun" pos="0.45 0.3 2.7" type="directional"/>
    <body name="tip_0_1" pos="0 0.3 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_1" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_0_1">
        <inertial pos="0.15 0.15 -0.0015" mass="0.063" diaginertia="0.000472547 0.000472547 0.000945"/>
        <joint name="pitch_0_1" axis="0 1 0"/>
        <joint name="roll_0_1" axis="1 0 0"/>
        <geom name="cell_0_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 0.0798069 -0.0015" type="box"/>
        <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 0.0798069 -0.001503" type="box" material="panel"/>
        <body name="shoe_0_1_1" pos="0.3 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 0.0798069 -0.001506" type="box" material="panel"/>
        </body>
        <body name="shoe_0_1_2" pos="0.3 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_2" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 -0.0798069 -0.001509" type="box" material="panel"/>
        </body>
        <body name="shoe_0_1_3" pos="0 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_0_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_0_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_0_1_3" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 -0.0798069 -0.001512" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_0_2" pos="0 0.6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_0_2" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_1_0" pos="0.3 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_0" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_0">
        <inertial pos="0.15 0.15 -0.0015" mass="0.063" diaginertia="0.000472547 0.000472547 0.000945"/>
        <joint name="pitch_1_0" axis="0 1 0"/>
        <joint name="roll_1_0" axis="1 0 0"/>
        <geom name="cell_1_0" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 0.0798069 -0.0015" type="box"/>
        <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 0.0798069 -0.001503" type="box" material="panel"/>
        <body name="shoe_1_0_1" pos="0.3 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 0.0798069 -0.001506" type="box" material="panel"/>
        </body>
        <body name="shoe_1_0_2" pos="0.3 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_2" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 -0.0798069 -0.001509" type="box" material="panel"/>
        </body>
        <body name="shoe_1_0_3" pos="0 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_0_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_0_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_0_3" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 -0.0798069 -0.001512" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_1" pos="0.3 0.3 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_1" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_1_1">
        <inertial pos="0.15 0.15 -0.0015" mass="0.063" diaginertia="0.000472547 0.000472547 0.000945"/>
        <joint name="pitch_1_1" axis="0 1 0"/>
        <joint name="roll_1_1" axis="1 0 0"/>
        <geom name="cell_1_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 0.0798069 -0.0015" type="box"/>
        <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 0.0798069 -0.001503" type="box" material="panel"/>
        <body name="shoe_1_1_1" pos="0.3 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 0.0798069 -0.001506" type="box" material="panel"/>
        </body>
        <body name="shoe_1_1_2" pos="0.3 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_2" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 -0.0798069 -0.001509" type="box" material="panel"/>
        </body>
        <body name="shoe_1_1_3" pos="0 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_1_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_1_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_1_1_3" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 -0.0798069 -0.001512" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_1_2" pos="0.3 0.6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_1_2" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_2_0" pos="0.6 0 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_0" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_2_1" pos="0.6 0.3 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_1" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
      <body name="cell_2_1">
        <inertial pos="0.15 0.15 -0.0015" mass="0.063" diaginertia="0.000472547 0.000472547 0.000945"/>
        <joint name="pitch_2_1" axis="0 1 0"/>
        <joint name="roll_2_1" axis="1 0 0"/>
        <geom name="cell_2_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 0.0798069 -0.0015" type="box"/>
        <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 0.0798069 -0.001503" type="box" material="panel"/>
        <body name="shoe_2_1_1" pos="0.3 0 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_1_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_1_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_1" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 0.0798069 -0.001506" type="box" material="panel"/>
        </body>
        <body name="shoe_2_1_2" pos="0.3 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_2_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_2_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_2" class="panel" size="0.0798069 0.0798069 0.0015" pos="-0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="-0.0798069 -0.0798069 -0.001509" type="box" material="panel"/>
        </body>
        <body name="shoe_2_1_3" pos="0 0.3 0">
          <inertial pos="0 0 0" mass="0.3" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="shoe_2_1_3_x" type="slide" axis="1 0 0"/>
          <joint name="shoe_2_1_3_y" type="slide" axis="0 1 0"/>
          <geom name="shoe_2_1_3" class="panel" size="0.0798069 0.0798069 0.0015" pos="0.0798069 -0.0798069 -0.0015" type="box"/>
          <geom class="visual" size="0.0798069 0.0798069 0.001485" pos="0.0798069 -0.0798069 -0.001512" type="box" material="panel"/>
        </body>
      </body>
    </body>
    <body name="tip_2_2" pos="0.6 0.6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_2_2" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_3_1" pos="0.9 0.3 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_1" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="tip_3_2" pos="0.9 0.6 0">
      <inertial pos="0 0 0" mass="0.03" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="slide_3_2" type="slide" range="0 0.1" armature="7.47826" damping="1869.57"/>
      <geom class="visual" size="0.003 0.0535" pos="0 0 -0.0565" quat="0 1 0 0" type="cylinder" material="rod"/>
    </body>
    <body name="obj_0" pos="0.15 0.45 0.015">
      <inertial pos="0 0 0" mass="0.04995" diaginertia="3.2e-08 3.2e-08 3.2e-08"/>
      <joint name="obj_0" type="free" damping="0.005"/>
      <body name="obj_0_shell">
        <inertial pos="0 0 0" mass="5e-05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
        <joint name="obj_0_spin" type="ball"/>
        <geom name="obj_0" class="object" pos="0 0 -0.015" quat="1 0 0 0" type="mesh" friction="0.3 0 0" material="object" mesh="half_sphere"/>
      </body>
    </body>
    <body name="obj_1" pos="0.75 0.45 0.015">
      <inertial pos="0 0 0" mass="0.04995" diaginertia="3.2e-08 3.2e-08 3.2e-08"/>
      <joint name="obj_1" type="free" damping="0.005"/>
      <body name="obj_1_shell">
        <inertial pos="0 0 0" mass="5e-05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
        <joint name="obj_1_spin" type="ball"/>
        <geom name="obj_1" class="object" pos="0 0 -0.015" quat="1 0 0 0" type="mesh" friction="0.3 0 0" material="object" mesh="half_sphere"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <connect name="corner_0_1_1" body1="shoe_0_1_1" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_1_2" body1="shoe_0_1_2" body2="tip_1_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_0_1_3" body1="shoe_0_1_3" body2="tip_0_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_1" body1="shoe_1_0_1" body2="tip_2_0" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_2" body1="shoe_1_0_2" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_0_3" body1="shoe_1_0_3" body2="tip_1_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_1" body1="shoe_1_1_1" body2="tip_2_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_2" body1="shoe_1_1_2" body2="tip_2_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_1_1_3" body1="shoe_1_1_3" body2="tip_1_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_1" body1="shoe_2_1_1" body2="tip_3_1" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_2" body1="shoe_2_1_2" body2="tip_3_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
    <connect name="corner_2_1_3" body1="shoe_2_1_3" body2="tip_2_2" anchor="0 0 0" solref="0.004" solimp="0.95 0.99"/>
  </equality>

  <actuator>
    <general name="act_0_1" joint="slide_0_1" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_0_2" joint="slide_0_2" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_1_0" joint="slide_1_0" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_1_1" joint="slide_1_1" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_1_2" joint="slide_1_2" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_2_0" joint="slide_2_0" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_2_1" joint="slide_2_1" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_2_2" joint="slide_2_2" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_3_1" joint="slide_3_1" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
    <general name="act_3_2" joint="slide_3_2" ctrlrange="0 0.1" ctrllimited="true" forcelimited="true" forcerange="-43 43" actearly="true" input="pos" biastype="affine" gainprm="467391" biasprm="0 -467391"/>
  </actuator>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
