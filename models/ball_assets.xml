<!-- Materials the ball needs; included by every scene (inside <asset>). -->
<mujoco>
  <material name="baseball" rgba="0.96 0.95 0.90 1" specular="0.3" shininess="0.2"/>
  <material name="seam" rgba="0.80 0.08 0.08 1"/>
</mujoco>
