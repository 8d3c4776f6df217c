<!--
  Reacher: a two-link planar arm seen from above, three flat objects around its base. The
  scene file (scenes/reacher.yaml) places the objects, shows one shape geom of each and
  colours it at every reset. World frame: origin at the shoulder, x right and y up in the
  image; the arm moves in the z = 0.03 plane above the objects.
-->
<mujoco model="reacher">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" gravity="0 0 0"/>
  <visual>
    <global offwidth="512" offheight="512" fovy="45"/>
    <quality shadowsize="256" offsamples="0"/>
    <headlight ambient="0.6 0.6 0.6" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
    <map znear="0.1" zfar="2"/>
  </visual>
  <default>
    <geom contype="0" conaffinity="0"/>
    <!-- The scene file drives the joints kinematically (the fingertip's velocity): no
         actuators, and damping and armature play no part. -->
    <joint type="hinge" axis="0 0 1" damping="0.12" armature="0.002"/>
  </default>
  <worldbody>
    <light directional="true" castshadow="false" pos="0 0 1" dir="0 0 -1" diffuse="0.2 0.2 0.2"
           specular="0 0 0"/>
    <!-- At 0.6 m with a 45 degree field of view the camera sees +-0.25 m: the arm's reach
         (0.23 m) and the objects fill the 64x64 image, 0.78 cm per pixel. -->
    <camera name="top" mode="fixed" pos="0 0 0.6" quat="1 0 0 0" fovy="45"/>
    <geom name="floor" type="plane" size="0.32 0.32 0.1" rgba="0.55 0.55 0.55 1"/>
    <!-- Object slots: one geom per shape, each distinct at 64x64: a 9 cm square box, a 7 cm
         disc, a 13 x 3.2 cm bar. (At 7-8 cm each and 1 cm per pixel, boxes and discs looked
         alike and policies reached the object of the right colour but the wrong shape.) -->
    <body name="object_0" pos="0.15 0 0">
      <geom name="object_0_box" type="box" pos="0 0 0.004" size="0.045 0.045 0.004"/>
      <geom name="object_0_disc" type="cylinder" pos="0 0 0.004" size="0.035 0.004"/>
      <geom name="object_0_bar" type="box" pos="0 0 0.004" size="0.065 0.016 0.004"/>
    </body>
    <body name="object_1" pos="-0.15 0 0">
      <geom name="object_1_box" type="box" pos="0 0 0.004" size="0.045 0.045 0.004"/>
      <geom name="object_1_disc" type="cylinder" pos="0 0 0.004" size="0.035 0.004"/>
      <geom name="object_1_bar" type="box" pos="0 0 0.004" size="0.065 0.016 0.004"/>
    </body>
    <body name="object_2" pos="0 0.15 0">
      <geom name="object_2_box" type="box" pos="0 0 0.004" size="0.045 0.045 0.004"/>
      <geom name="object_2_disc" type="cylinder" pos="0 0 0.004" size="0.035 0.004"/>
      <geom name="object_2_bar" type="box" pos="0 0 0.004" size="0.065 0.016 0.004"/>
    </body>
    <geom name="base" type="cylinder" pos="0 0 0.02" size="0.02 0.02" rgba="0.2 0.2 0.2 1"/>
    <body name="upper_arm" pos="0 0 0.03">
      <joint name="shoulder"/>
      <geom name="upper_arm" type="capsule" fromto="0 0 0 0.12 0 0" size="0.012" mass="0.1"
            rgba="0.95 0.95 0.95 1"/>
      <body name="forearm" pos="0.12 0 0">
        <joint name="elbow" range="0.1 2.6" limited="true"/>
        <geom name="forearm" type="capsule" fromto="0 0 0 0.11 0 0" size="0.012" mass="0.05"
              rgba="0.95 0.95 0.95 1"/>
        <geom name="hand" type="sphere" pos="0.11 0 0" size="0.013" mass="0.01"
              rgba="0.2 0.2 0.2 1"/>
        <site name="fingertip" pos="0.11 0 0" size="0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
