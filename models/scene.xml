<!-- The full scene: the 2004 Four-Legged League field, the ball and one ERS-7.
     Open it with `mujoco-simulate models/scene.xml` (docs/field-and-perception.md).
     All simulation settings live here, once: the field and robot files are fragments.
     - timestep 2 ms: the 8 ms servo frame is 4 steps, a 33.3 ms camera frame about 17; a ball
       at 5 m/s moves 1 cm a step against 10 cm walls, so it cannot pass through them.
     - elliptic friction cones: the ball's rolling friction (condim 6) is bounded by the cone.
     - sparse Jacobian: the same equations as the dense one (MuJoCo 2.2's "auto" chooses dense
       below 60 degrees of freedom; this scene has 28) in a cheaper layout, 7-13% off a step
       here; it changes only the rounding, validated on the statistics in docs/performance.md
       ("The sparse Jacobian").
     - angles in degrees, as the facts and configs are written.
     - size: room for 100 contacts and 500 constraint rows a step (MuJoCo 2.2.2's defaults, kept
       by the flat scene). A trial uses 1.8-3.1 contacts and 22-30 rows a step on average, at
       most 9 and 51 in the benchmark's trials; larger sizes only make the buffer that every
       worker allocates and every reset clears larger (2000 rows: 50 MB, 0.1 s a worker), with
       the same results (docs/performance.md, "The constraint buffer"). -->
<mujoco model="ers7_field">
  <compiler angle="degree" autolimits="true" meshdir="." texturedir="."/>
  <option timestep="0.002" cone="elliptic" integrator="Euler" gravity="0 0 -9.81" jacobian="sparse"/>
  <size nconmax="100" njmax="500"/>
  <visual>
    <global offwidth="1280" offheight="960" azimuth="120" elevation="-30"/>
    <quality shadowsize="4096"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <map znear="0.005"/>
  </visual>
  <statistic center="0 0 0.1" extent="1.5"/>
  <include file="field/ball_class.xml"/>
  <include file="field/field.xml"/>
  <include file="ers7/ers7.xml"/>
  <!-- For mujoco-simulate ("Load key"): the ERS-7 standing in the hand-tuned gait's stance at
       the field's centre, facing the yellow goal, the ball 250 mm ahead of its neck base.
       tests/robot/model_test.cpp checks it stands and the ball lies ahead. Positions: the
       ball's free joint, the torso's, then the 16 joints; controls: the 16 servo targets. -->
  <keyframe>
    <key name="stand_ball_ahead" qpos="0.3175 0 0.0419123 1 0 0 0 4.51767e-05 3.25311e-18 0.11387 0.999547 -5.19028e-18 0.0300895 2.59443e-17 -0.641142 0.0774028 1.71283 -0.641142 0.0774028 1.71283 -0.58522 0.00042359 1.65667 -0.58522 0.00042359 1.65667 -0.0115072 5.81736e-19 -0.0114791 -0.0543767" ctrl="-0.645634 0.0760489 1.70142 -0.645634 0.0760489 1.70142 -0.589832 0 1.64921 -0.589832 0 1.64921 0 0 0 -0.0523599"/>
  </keyframe>
</mujoco>
