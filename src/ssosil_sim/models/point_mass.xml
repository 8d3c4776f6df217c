<!--
  Semantic goal navigation: a point mass on a walled 2 m x 2 m floor with two goal objects
  (target and distractor). The environment code moves the objects, picks each object's shape
  by moving the unused geom to the hidden group 5, and sets the colours at every reset.
  World frame: origin at the floor centre, x right and y up in the top-down image.
-->
<mujoco model="point_mass">
  <compiler angle="radian" coordinate="local"/>
  <!-- 10 ms physics step; with the default frame_skip of 10 an action lasts 0.1 s. -->
  <option timestep="0.01" integrator="Euler" gravity="0 0 -9.81"/>

  <visual>
    <!-- Offscreen buffer >= the largest image size EnvConfig::validate() allows; PointMassEnv
         shrinks it to the configured image size at load time. -->
    <global offwidth="512" offheight="512" fovy="45"/>
    <!-- Small shadow map: the shadow pass dominates render time on llvmpipe. No multisampling:
         4x MSAA costs ~2.5x in step+image throughput at 64x64 on llvmpipe. -->
    <quality shadowsize="256" offsamples="0"/>
    <!-- The headlight and the light both point straight down, so top faces get
         ambient + diffuse = 1 and render at their rgba; the high ambient share keeps the
         objects' thin side faces close to their colour. No specular: no highlights. -->
    <headlight ambient="0.6 0.6 0.6" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
    <map znear="0.5" zfar="5"/>
  </visual>

  <default>
    <!-- Nothing collides unless it says so; frictionless, so the agent slides along walls. -->
    <geom contype="0" conaffinity="0" friction="0 0 0"/>
    <default class="wall">
      <geom type="box" contype="1" conaffinity="1" rgba="0.32 0.32 0.32 1"/>
    </default>
    <default class="object">
      <geom contype="0" conaffinity="0" group="0" rgba="0.5 0.5 0.5 1"/>
    </default>
  </default>

  <worldbody>
    <!-- castshadow is off (speed); EnvConfig::shadows turns it on at load time. -->
    <light name="top" directional="true" castshadow="false" pos="0 0 3" dir="0 0 -1"
           ambient="0 0 0" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
    <!-- Fixed top-down camera: at 2.7 m with a 45 degree field of view it sees +-1.12 m,
         i.e. the floor and the walls. Default camera axes: image right = +x, up = +y. -->
    <camera name="top" mode="fixed" pos="0 0 2.7" quat="1 0 0 0" fovy="45"/>

    <!-- Floor spans [-1, 1] in x and y; visual only (the agent floats at a fixed height). -->
    <geom name="floor" type="plane" size="1 1 0.1" rgba="0.55 0.55 0.55 1"/>
    <geom name="wall_px" class="wall" pos=" 1.05 0 0.1" size="0.05 1.1 0.1"/>
    <geom name="wall_nx" class="wall" pos="-1.05 0 0.1" size="0.05 1.1 0.1"/>
    <geom name="wall_py" class="wall" pos="0  1.05 0.1" size="1.0 0.05 0.1"/>
    <geom name="wall_ny" class="wall" pos="0 -1.05 0.1" size="1.0 0.05 0.1"/>

    <!-- Goal objects: static bodies the agent passes over. Half-size 0.1 m = the success
         radius. Both shapes exist in each body; one is hidden at reset. -->
    <body name="target" pos="0.5 0.5 0">
      <geom name="target_cube" class="object" type="box" pos="0 0 0.012" size="0.1 0.1 0.01"/>
      <geom name="target_cylinder" class="object" type="cylinder" pos="0 0 0.012"
            size="0.1 0.01"/>
    </body>
    <body name="distractor" pos="-0.5 -0.5 0">
      <geom name="distractor_cube" class="object" type="box" pos="0 0 0.012"
            size="0.1 0.1 0.01"/>
      <geom name="distractor_cylinder" class="object" type="cylinder" pos="0 0 0.012"
            size="0.1 0.01"/>
    </body>

    <!-- Agent: a sphere on two slide joints; qpos = world (x, y) of its centre. It floats
         above the floor (no floor contact, no friction) and collides with the walls only.
         Damping 5 with a 3 N force: terminal speed 0.6 m/s (0.3 arena widths per second),
         slow and damped relative to the arena like dm_control's point_mass. At damping 2
         (1.5 m/s) the right action near the target depended on a velocity a pixel policy
         could not read from two frames, and learned policies stopped short of the target. -->
    <body name="agent" pos="0 0 0.08">
      <joint name="agent_x" type="slide" axis="1 0 0" damping="5" limited="false"/>
      <joint name="agent_y" type="slide" axis="0 1 0" damping="5" limited="false"/>
      <geom name="agent" type="sphere" size="0.06" mass="1" contype="1" conaffinity="1"
            rgba="0.95 0.95 0.95 1"/>
      <!-- The agent's centre, the effector of scenes/pointmass_scene.yaml (not rendered). -->
      <site name="agent"/>
    </body>
  </worldbody>

  <actuator>
    <!-- The 2-D action is a normalised force: ctrl in [-1, 1] times gear newtons. -->
    <motor name="force_x" joint="agent_x" gear="3" ctrlrange="-1 1" ctrllimited="true"/>
    <motor name="force_y" joint="agent_y" gear="3" ctrlrange="-1 1" ctrllimited="true"/>
  </actuator>
</mujoco>
