<!-- The ERS-7 on a flat carpet with a free 84 mm ball: the robot room's chin-trap tests. The
     field helper's models/scene.xml holds the real ball; this one only needs its size and mass
     (facts section 7: radius 42 mm, about 50 g; a thin shell's inertia 2/3 m r^2). -->
<mujoco model="ers7_flat_ball">
  <compiler angle="degree" inertiafromgeom="auto"/>
  <option timestep="0.002" integrator="Euler" cone="elliptic" impratio="1"/>
  <asset>
    <texture name="carpet" type="2d" builtin="checker" rgb1="0.18 0.45 0.2" rgb2="0.16 0.42 0.18"
             width="256" height="256"/>
    <material name="carpet" texture="carpet" texrepeat="20 20"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="carpet" type="plane" size="3 3 0.1" material="carpet" friction="1.0 0.005 0.0001"/>
    <body name="ball" pos="1 0 0.042">
      <freejoint name="ball"/>
      <inertial pos="0 0 0" mass="0.05" diaginertia="5.88e-5 5.88e-5 5.88e-5"/>
      <geom name="ball" type="sphere" size="0.042" rgba="1 0.45 0 1" friction="0.8 0.005 0.0005"
            condim="6" solref="0.005 1"/>
    </body>
  </worldbody>
  <include file="ers7.xml"/>
</mujoco>
