<!--
  The RoboCup 2004 Four-Legged League field and its ball, as an MJCF fragment.

  Included by a scene (models/scene.xml, models/field/field_only.xml), which supplies
  <compiler>, <option>, <size> and <visual>, and includes models/field/ball_class.xml (the
  ball's default class) before this file. Units: metres, kilograms. World frame: origin at
  the field centre on the carpet, x along the long axis (towards the yellow goal), y to the
  left seen from the blue goal, z up. This file uses no Euler angles, so it means the same
  under either compiler angle setting. Every number and its source: docs/field-and-perception.md.

  Layout (facts.md section 7):
    carpet   4.40 x 2.90 inside the walls: x in [-2.20, 2.20], y in [-1.45, 1.45]
    walls    0.10 thick, 0.10 high (height unverified), outside that rectangle
    corners  solid triangles with 0.50 legs along each wall
    goals    0.60 wide, 0.30 deep, 0.30 high, openings in the end walls; yellow at +x, blue at -x
    beacons  six posts 0.10 across, 0.40 tall, outside the side walls at x = -2.20, 0, +2.20,
             y = +-1.70 (positions chosen here: the 2004 ones are unverified)
  Geometry the tasks rely on is repeated in src/field/geometry.hpp; the test
  FieldModel.WallsInTheModelAreWhereFieldGeometrySaysTheyAre checks the two agree by casting rays.
-->
<mujoco model="field">
  <default>
    <default class="field_wall">
      <geom type="box" rgba="0.95 0.95 0.95 1" friction="0.3 0.005 0.0001" condim="3" solref="0.01 0.2"/>
    </default>
    <default class="field_goal">
      <geom type="box" friction="0.3 0.005 0.0001" condim="3" solref="0.01 0.2"/>
    </default>
    <!-- Visual only: lines and goal floors take no part in contacts. -->
    <default class="field_mark">
      <geom type="box" contype="0" conaffinity="0" group="1" rgba="1 1 1 1"/>
    </default>
    <default class="field_beacon">
      <geom type="cylinder" size="0.05 0.05" friction="0.5 0.005 0.0001" condim="3"/>
    </default>
  </default>

  <asset>
    <texture name="field_carpet_tex" type="2d" builtin="flat" rgb1="0.16 0.55 0.22"
             rgb2="0.13 0.47 0.19" mark="random" random="0.08" markrgb="0.2 0.62 0.26"
             width="256" height="256"/>
    <material name="field_carpet" texture="field_carpet_tex" texrepeat="8 6" specular="0"
              shininess="0" reflectance="0"/>
    <material name="field_surround" rgba="0.45 0.45 0.47 1" specular="0"/>
    <!-- Corner triangles as prisms, one mesh per corner so no rotation is needed. -->
    <mesh name="field_corner_pp" vertex="0 0 0  -0.5 0 0  0 -0.5 0  0 0 0.1  -0.5 0 0.1  0 -0.5 0.1"/>
    <mesh name="field_corner_pn" vertex="0 0 0  -0.5 0 0  0 0.5 0   0 0 0.1  -0.5 0 0.1  0 0.5 0.1"/>
    <mesh name="field_corner_np" vertex="0 0 0  0.5 0 0  0 -0.5 0   0 0 0.1  0.5 0 0.1  0 -0.5 0.1"/>
    <mesh name="field_corner_nn" vertex="0 0 0  0.5 0 0  0 0.5 0    0 0 0.1  0.5 0 0.1  0 0.5 0.1"/>
  </asset>

  <worldbody>
    <!-- The carpet. A plane collides everywhere (goal floors included); its drawn size is the
         playing area. Friction 1.0: rubber paws on low-pile carpet (MuJoCo uses the larger of
         the two geoms' values, so this is the least any paw gets); the ball brings its own
         rolling resistance (see the ball below). -->
    <geom name="carpet" type="plane" size="2.2 1.45 0.1" material="field_carpet"
          friction="1.0 0.005 0.0001" condim="3"/>
    <!-- Side walls (y = +-1.45 inner faces), long enough to close the corners. -->
    <geom name="wall_ypos" class="field_wall" pos="0 1.5 0.05" size="2.3 0.05 0.05"/>
    <geom name="wall_yneg" class="field_wall" pos="0 -1.5 0.05" size="2.3 0.05 0.05"/>
    <!-- End walls (x = +-2.20 inner faces), each in two pieces either side of the goal mouth. -->
    <geom name="wall_xpos_ypos" class="field_wall" pos="2.25 0.925 0.05" size="0.05 0.625 0.05"/>
    <geom name="wall_xpos_yneg" class="field_wall" pos="2.25 -0.925 0.05" size="0.05 0.625 0.05"/>
    <geom name="wall_xneg_ypos" class="field_wall" pos="-2.25 0.925 0.05" size="0.05 0.625 0.05"/>
    <geom name="wall_xneg_yneg" class="field_wall" pos="-2.25 -0.925 0.05" size="0.05 0.625 0.05"/>
    <!-- Corner triangles: 0.5 m legs along the end and side walls. -->
    <geom name="wall_corner_xpos_ypos" class="field_wall" type="mesh" mesh="field_corner_pp" pos="2.2 1.45 0"/>
    <geom name="wall_corner_xpos_yneg" class="field_wall" type="mesh" mesh="field_corner_pn" pos="2.2 -1.45 0"/>
    <geom name="wall_corner_xneg_ypos" class="field_wall" type="mesh" mesh="field_corner_np" pos="-2.2 1.45 0"/>
    <geom name="wall_corner_xneg_yneg" class="field_wall" type="mesh" mesh="field_corner_nn" pos="-2.2 -1.45 0"/>

    <!-- Goals: interior x in [2.20, 2.50] (mirrored for blue), |y| < 0.30, z < 0.30; walls
         0.10 thick like the field walls, a 0.02 roof. -->
    <geom name="wall_goal_yellow_back" class="field_goal" pos="2.55 0 0.15" size="0.05 0.4 0.15" rgba="1 0.85 0 1"/>
    <geom name="wall_goal_yellow_ypos" class="field_goal" pos="2.4 0.35 0.15" size="0.2 0.05 0.15" rgba="1 0.85 0 1"/>
    <geom name="wall_goal_yellow_yneg" class="field_goal" pos="2.4 -0.35 0.15" size="0.2 0.05 0.15" rgba="1 0.85 0 1"/>
    <geom name="wall_goal_yellow_roof" class="field_goal" pos="2.4 0 0.31" size="0.2 0.4 0.01" rgba="1 0.85 0 1"/>
    <geom name="wall_goal_blue_back" class="field_goal" pos="-2.55 0 0.15" size="0.05 0.4 0.15" rgba="0.3 0.65 1 1"/>
    <geom name="wall_goal_blue_ypos" class="field_goal" pos="-2.4 0.35 0.15" size="0.2 0.05 0.15" rgba="0.3 0.65 1 1"/>
    <geom name="wall_goal_blue_yneg" class="field_goal" pos="-2.4 -0.35 0.15" size="0.2 0.05 0.15" rgba="0.3 0.65 1 1"/>
    <geom name="wall_goal_blue_roof" class="field_goal" pos="-2.4 0 0.31" size="0.2 0.4 0.01" rgba="0.3 0.65 1 1"/>

    <!-- Beacons: a white post 0.20 high carrying two 0.10 colour bands; named top_bottom.
         A site at the join of the bands marks each beacon's centre for landmark tasks. -->
    <body name="beacon_pink_yellow" pos="2.2 1.7 0">
      <geom name="beacon_pink_yellow_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_pink_yellow_bottom" class="field_beacon" pos="0 0 0.25" rgba="1 0.85 0 1"/>
      <geom name="beacon_pink_yellow_top" class="field_beacon" pos="0 0 0.35" rgba="1 0.4 0.7 1"/>
      <site name="beacon_pink_yellow" pos="0 0 0.3" size="0.01"/>
    </body>
    <body name="beacon_yellow_pink" pos="2.2 -1.7 0">
      <geom name="beacon_yellow_pink_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_yellow_pink_bottom" class="field_beacon" pos="0 0 0.25" rgba="1 0.4 0.7 1"/>
      <geom name="beacon_yellow_pink_top" class="field_beacon" pos="0 0 0.35" rgba="1 0.85 0 1"/>
      <site name="beacon_yellow_pink" pos="0 0 0.3" size="0.01"/>
    </body>
    <body name="beacon_pink_green" pos="0 1.7 0">
      <geom name="beacon_pink_green_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_pink_green_bottom" class="field_beacon" pos="0 0 0.25" rgba="0.1 0.7 0.3 1"/>
      <geom name="beacon_pink_green_top" class="field_beacon" pos="0 0 0.35" rgba="1 0.4 0.7 1"/>
      <site name="beacon_pink_green" pos="0 0 0.3" size="0.01"/>
    </body>
    <body name="beacon_green_pink" pos="0 -1.7 0">
      <geom name="beacon_green_pink_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_green_pink_bottom" class="field_beacon" pos="0 0 0.25" rgba="1 0.4 0.7 1"/>
      <geom name="beacon_green_pink_top" class="field_beacon" pos="0 0 0.35" rgba="0.1 0.7 0.3 1"/>
      <site name="beacon_green_pink" pos="0 0 0.3" size="0.01"/>
    </body>
    <body name="beacon_pink_blue" pos="-2.2 -1.7 0">
      <geom name="beacon_pink_blue_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_pink_blue_bottom" class="field_beacon" pos="0 0 0.25" rgba="0.3 0.65 1 1"/>
      <geom name="beacon_pink_blue_top" class="field_beacon" pos="0 0 0.35" rgba="1 0.4 0.7 1"/>
      <site name="beacon_pink_blue" pos="0 0 0.3" size="0.01"/>
    </body>
    <body name="beacon_blue_pink" pos="-2.2 1.7 0">
      <geom name="beacon_blue_pink_post" class="field_beacon" pos="0 0 0.1" size="0.05 0.1" rgba="1 1 1 1"/>
      <geom name="beacon_blue_pink_bottom" class="field_beacon" pos="0 0 0.25" rgba="1 0.4 0.7 1"/>
      <geom name="beacon_blue_pink_top" class="field_beacon" pos="0 0 0.35" rgba="0.3 0.65 1 1"/>
      <site name="beacon_blue_pink" pos="0 0 0.3" size="0.01"/>
    </body>

    <!-- Everything drawn but never touched, in one static body that the <contact> section
         excludes from the world body: MuJoCo 2.2 pairs the world body with every body at every
         step and walks all its geoms, so visual-only geoms there cost time for nothing
         (docs/performance.md). The surround, the goal floors and the markings: -->
    <body name="field_markings">
      <geom name="surround" type="plane" pos="0 0 -0.002" size="3.2 2.4 0.1"
            material="field_surround" contype="0" conaffinity="0" group="1"/>
      <geom name="goal_floor_yellow" class="field_mark" pos="2.35 0 0.0005" size="0.15 0.3 0.0005"
            material="field_carpet"/>
      <geom name="goal_floor_blue" class="field_mark" pos="-2.35 0 0.0005" size="0.15 0.3 0.0005"
            material="field_carpet"/>

      <!-- Markings (visual only): centre line and a centre circle of 0.30 m diameter drawn as a
           white disc under a carpet-coloured one. -->
      <geom name="line_centre" class="field_mark" pos="0 0 0.0006" size="0.0125 1.45 0.0005"/>
      <geom name="line_circle" class="field_mark" type="cylinder" pos="0 0 0.0006" size="0.15 0.0005"/>
      <geom name="line_circle_inner" class="field_mark" type="cylinder" pos="0 0 0.0008"
            size="0.1375 0.0005" material="field_carpet"/>
      <geom name="line_centre_inner_mask" class="field_mark" pos="0 0 0.001" size="0.0125 0.1375 0.0005"/>
    </body>

    <!-- The ball: orange plastic, radius 0.042 m, 0.05 kg (mass unverified), a thin hollow
         shell so I = 2/3 m r^2 = 5.88e-5 kg m^2. MuJoCo takes the larger of two geoms' friction
         values and condim, and averages their solref, so condim 6 here gives every ball contact
         rolling resistance: 4 mm against the carpet (rolling deceleration 0.6 g mu_r / r =
         0.56 m/s^2), sliding 1.0 on the carpet (the carpet's), 0.3 on the walls. solref
         0.01 s / damping ratio 0.2 on the ball and the walls makes wall bounces lively
         (restitution about 0.4-0.5); against the critically damped carpet the mix (0.015 s,
         0.6) absorbs a drop (restitution about 0.2). Measured: tests/robot/ball_world_test.cpp. -->
    <body name="ball" pos="0 0 0.042">
      <freejoint name="ball_root"/>
      <inertial pos="0 0 0" mass="0.05" diaginertia="5.88e-5 5.88e-5 5.88e-5"/>
      <geom name="ball" class="ball"/>
    </body>
  </worldbody>

  <contact>
    <!-- Static bodies never collide with the world body (both are welded to it, and MuJoCo
         filters such pairs); excluding them skips the geom loops MuJoCo would run for nothing. -->
    <exclude body1="world" body2="field_markings"/>
    <exclude body1="world" body2="beacon_pink_yellow"/>
    <exclude body1="world" body2="beacon_yellow_pink"/>
    <exclude body1="world" body2="beacon_pink_green"/>
    <exclude body1="world" body2="beacon_green_pink"/>
    <exclude body1="world" body2="beacon_pink_blue"/>
    <exclude body1="world" body2="beacon_blue_pink"/>
  </contact>
</mujoco>
