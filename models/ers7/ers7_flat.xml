<!-- The ERS-7 alone on a flat carpet: the default scene of the robot room's tests and CLI until
     the field scene (models/scene.xml) lands. Option choices: docs/robot-model.md. -->
<mujoco model="ers7_flat">
  <compiler angle="degree" inertiafromgeom="auto"/>
  <!-- 2 ms = 4 physics steps per 8 ms servo frame; semi-implicit Euler (joint damping is
       integrated implicitly); elliptic friction cones (no pyramid anisotropy in foot slip). -->
  <option timestep="0.002" integrator="Euler" cone="elliptic" impratio="1"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="carpet" type="2d" builtin="checker" rgb1="0.18 0.45 0.2" rgb2="0.16 0.42 0.18"
             width="256" height="256"/>
    <material name="carpet" texture="carpet" texrepeat="20 20"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="carpet" type="plane" size="3 3 0.1" material="carpet" friction="1.0 0.005 0.0001"/>
  </worldbody>
  <include file="ers7.xml"/>
  <!-- "stand": the robot settled in default_stance() (src/robot/robot.cpp); load it in
       mujoco-simulate with "Load key". A test keeps its ctrl equal to default_stance(). -->
  <keyframe>
    <key name="stand" qpos="7.7068e-05 0 0.12439 1 0 0.00069873 0 -0.70288 0.0006184 1.4105 -0.70288 0.0006184 1.4105 -0.73645 0.00034901 1.5782 -0.73645 0.00034901 1.5782 -0.0094176 0 -0.011399 -0.054443" ctrl="-0.70378 0 1.4025 -0.70378 0 1.4025 -0.73741 0 1.5727 -0.73741 0 1.5727 0 0 0 -0.05236"/>
  </keyframe>
</mujoco>
