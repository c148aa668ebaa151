<!-- A regulation baseball on a free joint. Included by every scene (inside <worldbody>).
     Mass, radius and inertia are the defaults; ballthrow overrides them per pitch through MjSpec.
     The inertia is set explicitly (isotropic: the paper's I), never computed from the geom. -->
<mujoco>
  <body name="ball" pos="0 16.46 1.83">
    <freejoint name="ball"/>
    <inertial pos="0 0 0" mass="0.145" diaginertia="7.898e-5 7.898e-5 7.898e-5"/>
    <geom name="ball" type="sphere" size="0.0369" material="baseball" contype="1" conaffinity="1"
          condim="3" priority="1" friction="0.5 0.005 0.0001" solref="0.005 0.3"/>
    <!-- Two stitched rings painted on the ball make its spin visible in videos (no physics). -->
    <geom name="seam_a" type="cylinder" size="0.0372 0.0012" euler="90 0 0" material="seam"
          contype="0" conaffinity="0" mass="0" group="1"/>
    <geom name="seam_b" type="cylinder" size="0.0372 0.0012" euler="0 90 0" material="seam"
          contype="0" conaffinity="0" mass="0" group="1"/>
    <camera name="ball_track" mode="trackcom" pos="3.0 -1.2 0.6" xyaxes="0.37 0.93 0 -0.18 0.07 0.98" fovy="40"/>
  </body>
</mujoco>
