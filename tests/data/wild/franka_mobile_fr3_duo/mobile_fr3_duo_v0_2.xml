<mujoco model="mobile_fr3_duo_v0_2">
  <compiler angle="radian" meshdir="assets"/>

  <default>
    <default class="mobile_fr3_duo_v0_2">
      <joint damping="0.003" armature="0.195" frictionloss="0.2"/>
      <position inheritrange="1"/>
      <default class="visual">
        <geom type="mesh" group="2" contype="0" conaffinity="0"/>
      </default>
      <default class="collision">
        <geom type="mesh" group="3" mass="0" density="0"/>
      </default>
      <site size="0.001" rgba="0.5 0.5 0.5 0.3" group="4"/>
    </default>
  </default>

  <asset>
    <material name="black" rgba=".2 .2 .2 1"/>
    <material name="white" rgba="1 1 1 1"/>
    <material name="red" rgba="1 0.072272 0.039546 1"/>
    <material name="gray" rgba="0.863156 0.863156 0.863157 1"/>
    <material name="button_green" rgba="0.102241 0.571125 0.102242 1"/>
    <material name="button_red" rgba="0.520996 0.008023 0.013702 1"/>
    <material name="button_blue" rgba="0.024157 0.445201 0.737911 1"/>
    <material name="orange" rgba="0.8 0.6 0.2 1"/>
    <material name="dark_gray" rgba="0.3 0.3 0.3 1"/>
    <!-- Platform materials -->
    <material name="tmr_red" rgba="0.745 0.196 0.196 1"/>
    <material name="tmr_yellow" rgba="0.937 0.937 0.153 1"/>
    <material name="tmr_white" rgba="0.98 0.98 0.98 1"/>
    <material name="tmr_black" rgba="0.05 0.05 0.05 1"/>
    <material name="tmr_gray" rgba="0.745 0.745 0.745 1"/>
    <material name="spine_dark_gray" rgba="0.412 0.412 0.412 1"/>
    <material name="head_cream" rgba="1.0 0.984 0.875 1"/>
    <material name="mount_gray" rgba="0.439 0.439 0.439 1"/>

    <!-- Mobile base meshes -->
    <mesh name="tmrv0_2_vis_red" file="tmrv0_2_red.obj"/>
    <mesh name="tmrv0_2_vis_black" file="tmrv0_2_black.obj"/>
    <mesh name="tmrv0_2_vis_white" file="tmrv0_2_white.obj"/>
    <mesh name="tmrv0_2_vis_yellow" file="tmrv0_2_yellow.obj"/>
    <mesh name="tmrv0_2_vis_gray" file="tmrv0_2_gray.obj"/>
    <mesh name="tmrv0_2_coll" file="tmrv0_2.stl"/>

    <!-- Spine meshes -->
    <mesh name="franka_spine_vis_white" file="franka_spine_white.obj"/>
    <mesh name="franka_spine_vis_dark_gray" file="franka_spine_dark_gray.obj"/>
    <mesh name="franka_spine_vis_black" file="franka_spine_black.obj"/>
    <mesh name="franka_spine_coll" file="franka_spine.stl"/>

    <!-- Head meshes -->
    <mesh name="franka_head" file="franka_head.obj"/>
    <mesh name="franka_head_coll" file="franka_head.stl"/>

    <!-- Mount meshes -->
    <mesh name="fr3_duo_mount" file="fr3_duo_mount.obj"/>
    <mesh name="fr3_duo_mount_coll" file="fr3_duo_mount.stl"/>
    <mesh name="fr3_duo_cover" file="fr3_duo_cover.obj"/>
    <mesh name="fr3_duo_cover_coll" file="fr3_duo_cover.stl"/>

    <!-- Arm visual meshes (shared by both arms) -->
    <mesh file="link0_0.obj"/>
    <mesh file="link0_1.obj"/>
    <mesh file="link0_2.obj"/>
    <mesh file="link0_3.obj"/>
    <mesh file="link0_4.obj"/>
    <mesh file="link0_5.obj"/>
    <mesh file="link1_3.obj"/>
    <mesh file="link2_3.obj"/>
    <mesh file="link3_3.obj"/>
    <mesh file="link4_3.obj"/>
    <mesh file="link5_3.obj"/>
    <mesh file="link5_4.obj"/>
    <mesh file="link6_0.obj"/>
    <mesh file="link6_1.obj"/>
    <mesh file="link6_2.obj"/>
    <mesh file="link6_3.obj"/>
    <mesh file="link6_4.obj"/>
    <mesh file="link6_5.obj"/>
    <mesh file="link6_6.obj"/>
    <mesh file="link6_7.obj"/>
    <mesh file="link6_8.obj"/>
    <mesh file="link6_9.obj"/>
    <mesh file="link7_0.obj"/>
    <mesh file="link7_1.obj"/>
    <mesh file="link7_2.obj"/>
    <mesh file="link7_3.obj"/>
    <mesh file="link7_4.obj"/>
    <mesh file="link7_5.obj"/>
    <mesh file="link7_6.obj"/>

    <!-- Arm collision meshes (shared by both arms) -->
    <mesh name="link0_coll" file="link0.stl"/>
    <mesh name="link1_coll" file="link1.stl"/>
    <mesh name="link2_coll" file="link2.stl"/>
    <mesh name="link3_coll" file="link3.stl"/>
    <mesh name="link4_coll" file="link4.stl"/>
    <mesh name="link5_coll" file="link5.stl"/>
    <mesh name="link6_coll" file="link6.stl"/>
    <mesh name="link7_coll" file="link7.stl"/>
  </asset>

  <worldbody>
    <body name="base" childclass="mobile_fr3_duo_v0_2">
      <!-- Planar base joints (x, y, theta) -->
      <body name="virtual_x">
        <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
        <joint name="planar_x" type="slide" axis="1 0 0" range="-10 10" damping="100"/>
        <body name="virtual_y">
          <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
          <joint name="planar_y" type="slide" axis="0 1 0" range="-10 10" damping="100"/>
          <body name="base_link">
            <joint name="planar_theta" axis="0 0 1" range="-3.14159 3.14159" damping="100"/>
            <!-- Mobile base body -->
            <geom type="mesh" mesh="tmrv0_2_vis_red" material="tmr_red" class="visual"/>
            <geom type="mesh" mesh="tmrv0_2_vis_black" material="tmr_black" class="visual"/>
            <geom type="mesh" mesh="tmrv0_2_vis_white" material="tmr_white" class="visual"/>
            <geom type="mesh" mesh="tmrv0_2_vis_yellow" material="tmr_yellow" class="visual"/>
            <geom type="mesh" mesh="tmrv0_2_vis_gray" material="tmr_gray" class="visual"/>
            <geom type="mesh" mesh="tmrv0_2_coll" class="collision"/>
            <body name="base_inertia">
              <inertial pos="0.006619 -0.00221 0.184355" quat="2.93233e-05 0.6886 -0.0048197 0.725125" mass="88.9542"
                diaginertia="5.84851 4.16234 3.23852"/>
            </body>

            <!-- Front caster wheel -->
            <body name="caster_front_left_fixed_link" pos="0.3 0.2 0.08">
              <inertial pos="-0.02365 5e-05 -0.03651" quat="0.611471 -0.283001 -0.248575 0.695862" mass="0.7"
                diaginertia="0.000704326 0.000699183 0.000280606"/>
              <geom size="0.02 0.015 0.0015" pos="0 0 -0.0015" type="box" rgba="0.3 0.3 0.3 1"/>
              <body name="caster_front_left_steering_link">
                <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                <joint name="caster_front_left_steering_joint" axis="0 0 1"/>
                <body name="caster_front_left_link" pos="-0.035 0 -0.05">
                  <inertial pos="0 0 0" mass="0.001" diaginertia="0.0001 0.0001 0.0001"/>
                  <joint name="caster_front_left_joint" axis="0 1 0"/>
                  <geom size="0.03 0.0075" quat="0.707107 0.707107 0 0" type="cylinder" rgba="1 0.5 0 1"/>
                </body>
              </body>
            </body>

            <!-- Front argo drive -->
            <body name="argo_drive_front_fixed_link" pos="0.3 -0.2 0.05">
              <inertial pos="-0.00019 0.04522 0.02947" quat="0.511876 0.485802 -0.491273 0.510519" mass="11.5"
                diaginertia="0.0893767 0.0706064 0.0342234"/>
              <geom size="0.085 0.125 0.0385" pos="0 0.04 0.0345" type="box" rgba="0.3 0.3 0.3 1"/>
              <body name="argo_drive_front_steering_link">
                <inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
                <joint name="tmrv0_2_joint_0" axis="0 0 1" damping="20" frictionloss="5"/>
                <body name="argo_drive_front_link">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="2.5"
                    diaginertia="0.003125 0.00189583 0.00189583"/>
                  <joint name="tmrv0_2_joint_1" axis="0 1 0" damping="5" frictionloss="1"/>
                  <geom size="0.05 0.02" quat="0.707107 0.707107 0 0" type="cylinder" rgba="0.8 0.6 0.2 1"/>
                </body>
              </body>
            </body>

            <!-- Rocker arm -->
            <body name="rocker_arm_link" pos="-0.3 0 0.0845">
              <inertial pos="-0.000344 -0.021232 0.038239" quat="0.512771 0.484686 -0.487202 0.514567" mass="5.18397"
                diaginertia="0.0836492 0.0770044 0.0305306"/>
              <joint name="rocker_arm_joint" axis="1 0 0" range="-0.16 0.18"/>
              <!-- Rear caster wheel -->
              <body name="caster_rear_right_fixed_link" pos="0 -0.2 -0.0045">
                <inertial pos="-0.02365 5e-05 -0.03651" quat="0.611471 -0.283001 -0.248575 0.695862" mass="0.7"
                  diaginertia="0.000704326 0.000699183 0.000280606"/>
                <geom size="0.02 0.015 0.0015" pos="0 0 -0.0015" type="box" rgba="0.3 0.3 0.3 1"/>
                <body name="caster_rear_right_steering_link">
                  <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                  <joint name="caster_rear_right_steering_joint" axis="0 0 1"/>
                  <body name="caster_rear_right_link" pos="-0.035 0 -0.05">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="0.0001 0.0001 0.0001"/>
                    <joint name="caster_rear_right_joint" axis="0 1 0"/>
                    <geom size="0.03 0.0075" quat="0.707107 0.707107 0 0" type="cylinder" rgba="1 0.5 0 1"/>
                  </body>
                </body>
              </body>
              <!-- Rear argo drive -->
              <body name="argo_drive_rear_fixed_link" pos="0 0.2 -0.0345">
                <inertial pos="-0.00019 -0.04522 0.02947" quat="0.491273 0.510519 -0.511876 0.485802" mass="11.5"
                  diaginertia="0.0893767 0.0706064 0.0342234"/>
                <geom size="0.085 0.125 0.0385" pos="0 -0.04 0.0345" type="box" rgba="0.3 0.3 0.3 1"/>
                <body name="argo_drive_rear_steering_link">
                  <inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
                  <joint name="tmrv0_2_joint_2" axis="0 0 1" damping="20" frictionloss="5"/>
                  <body name="argo_drive_rear_link">
                    <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="2.5"
                      diaginertia="0.003125 0.00189583 0.00189583"/>
                    <joint name="tmrv0_2_joint_3" axis="0 1 0" damping="5" frictionloss="1"/>
                    <geom size="0.05 0.02" quat="0.707107 0.707107 0 0" type="cylinder" rgba="0.8 0.6 0.2 1"/>
                  </body>
                </body>
              </body>
            </body>

            <!-- Spine -->
            <body name="franka_spine" pos="0.138289 0 0.35">
              <inertial pos="0.042358 0.000378 0.495198" quat="0.998751 -0.000119517 -0.0484248 -0.0123402"
                mass="21.9091" diaginertia="3.36815 3.32454 0.252332"/>
              <geom type="mesh" mesh="franka_spine_vis_white" material="tmr_white" class="visual"/>
              <geom type="mesh" mesh="franka_spine_vis_dark_gray" material="spine_dark_gray" class="visual"/>
              <geom type="mesh" mesh="franka_spine_vis_black" material="tmr_black" class="visual"/>
              <geom name="franka_spine_collision" type="mesh" mesh="franka_spine_coll" class="collision"/>
              <body name="franka_spine_mounting_point" pos="0.266711 0 0.1">
                <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                <joint name="franka_spine_vertical_joint" type="slide" axis="0 0 1" range="0 0.85"/>

                <!-- Mount -->
                <body name="fr3_duo_mount_mounting_point">
                  <inertial pos="-0.011817 -5e-05 0.044431" quat="0.666904 0.66701 0.234963 -0.234796" mass="4.09385"
                    diaginertia="0.0236957 0.0204768 0.0164193"/>
                  <geom type="mesh" mesh="fr3_duo_mount" material="mount_gray" class="visual"/>
                  <geom type="mesh" mesh="fr3_duo_mount_coll" class="collision"/>
                  <geom pos="0 0 0.068" type="mesh" mesh="fr3_duo_cover" material="white" class="visual"/>
                  <geom pos="0 0 0.068" type="mesh" mesh="fr3_duo_cover_coll" class="collision"/>

                  <!-- Head -->
                  <body name="head_link" pos="0 0 0.167">
                    <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
                    <geom type="mesh" mesh="franka_head" material="head_cream" class="visual"/>
                    <geom type="mesh" mesh="franka_head_coll" class="collision"/>
                  </body>

                  <body name="fr3_duo_mount_origin" pos="0.037 0 0.05">

                    <!-- ==================== Left Arm ==================== -->
                    <body name="fr3_duo_mount_left" pos="0 0.05018 0"
                      quat="0.867337 -0.435079 0.023169 -0.240615">
                      <body name="left_base">
                        <body name="left_fr3v2_link0">
                          <inertial pos="-0.0172 0.0004 0.0745" quat="0.661377 -0.250161 -0.250161 0.661377"
                            mass="2.3966" diaginertia="0.0115 0.0107656 0.00673444"/>
                          <geom mesh="link0_0" material="red" class="visual"/>
                          <geom mesh="link0_1" material="white" class="visual"/>
                          <geom mesh="link0_2" material="black" class="visual"/>
                          <geom mesh="link0_3" material="black" class="visual"/>
                          <geom mesh="link0_4" material="white" class="visual"/>
                          <geom mesh="link0_5" material="gray" class="visual"/>
                          <geom name="left_fr3v2_link0_collision" mesh="link0_coll" class="collision"/>
                          <body name="left_fr3v2_link1" pos="0 0 0.333">
                            <inertial pos="-0.00458 0.027016 -0.0618"
                              quat="0.989811 0.110789 0.00992127 0.0888923" mass="2.4377"
                              diaginertia="0.0233003 0.0222611 0.00463865"/>
                            <joint name="left_fr3v2_joint1" axis="0 0 1" range="-2.90074 2.90074"
                              actuatorfrcrange="-87 87"/>
                            <geom name="left_fr3v2_link1_collision" class="collision" mesh="link1_coll"/>
                            <geom mesh="link1_3" material="white" class="visual"/>
                            <body name="left_fr3v2_link2" quat="0.707107 -0.707107 0 0">
                              <inertial pos="-0.01063 -0.184739 -0.010479"
                                quat="0.644329 0.758803 -0.0323054 0.0895283" mass="2.2375"
                                diaginertia="0.0192001 0.0173406 0.0052593"/>
                              <joint name="left_fr3v2_joint2" axis="0 0 1" range="-1.83609 1.83609"
                                actuatorfrcrange="-87 87"/>
                              <geom name="left_fr3v2_link2_collision" class="collision" mesh="link2_coll"/>
                              <geom mesh="link2_3" material="white" class="visual"/>
                              <body name="left_fr3v2_link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
                                <inertial pos="0.091995 0.023003 0.047348"
                                  quat="0.877348 -0.0280595 -0.265819 0.398514" mass="2.19638"
                                  diaginertia="0.0146052 0.0104212 0.00447362"/>
                                <joint name="left_fr3v2_joint3" axis="0 0 1" range="-2.90074 2.90074"
                                  actuatorfrcrange="-87 87"/>
                                <geom name="left_fr3v2_link3_collision" class="collision" mesh="link3_coll"/>
                                <geom mesh="link3_3" material="white" class="visual"/>
                                <body name="left_fr3v2_link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
                                  <inertial pos="-0.084334 0.096836 0.006248"
                                    quat="0.725019 0.567552 -0.379628 -0.0900828" mass="2.18642"
                                    diaginertia="0.0126388 0.00973606 0.00442618"/>
                                  <joint name="left_fr3v2_joint4" axis="0 0 1" range="-3.07702 -0.116937"
                                    actuatorfrcrange="-87 87"/>
                                  <geom name="left_fr3v2_link4_collision" class="collision" mesh="link4_coll"/>
                                  <geom mesh="link4_3" material="white" class="visual"/>
                                  <body name="left_fr3v2_link5" pos="-0.0825 0.384 0"
                                    quat="0.707107 -0.707107 0 0">
                                    <inertial pos="3.9e-05 0.011821 -0.054936"
                                      quat="0.993747 -0.0901363 0.0101557 0.0651102" mass="2.19078"
                                      diaginertia="0.0318998 0.0305191 0.0038801"/>
                                    <joint name="left_fr3v2_joint5" axis="0 0 1" range="-2.8763 2.8763"
                                      actuatorfrcrange="-12 12"/>
                                    <geom name="left_fr3v2_link5_collision" class="collision" mesh="link5_coll"/>
                                    <geom mesh="link5_3" material="white" class="visual"/>
                                    <geom mesh="link5_4" material="black" class="visual"/>
                                    <body name="left_fr3v2_link6" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.069627 -0.016716 -0.037235"
                                        quat="-0.141552 0.574736 0.130817 0.795317" mass="1.58358"
                                        diaginertia="0.0047496 0.0041461 0.0024043"/>
                                      <joint name="left_fr3v2_joint6" axis="0 0 1" range="0.439823 4.62163"
                                        actuatorfrcrange="-12 12"/>
                                      <geom name="left_fr3v2_link6_collision" class="collision" mesh="link6_coll"/>
                                      <geom mesh="link6_0" material="white" class="visual"/>
                                      <geom mesh="link6_1" material="gray" class="visual"/>
                                      <geom mesh="link6_2" material="white" class="visual"/>
                                      <geom mesh="link6_3" material="white" class="visual"/>
                                      <geom mesh="link6_4" material="button_green" class="visual"/>
                                      <geom mesh="link6_5" material="button_red" class="visual"/>
                                      <geom mesh="link6_6" material="gray" class="visual"/>
                                      <geom mesh="link6_7" material="white" class="visual"/>
                                      <geom mesh="link6_8" material="button_blue" class="visual"/>
                                      <geom mesh="link6_9" material="black" class="visual"/>
                                      <body name="left_fr3v2_link7" pos="0.088 0 0"
                                        quat="0.707107 0.707107 0 0">
                                        <inertial pos="-0.014555 0.00923 0.065858"
                                          quat="0.70836 0.00347393 0.0424735 0.704564" mass="0.698686"
                                          diaginertia="0.00110022 0.000899844 0.000699938"/>
                                        <joint name="left_fr3v2_joint7" axis="0 0 1" range="-3.05083 3.05083"
                                          actuatorfrcrange="-12 12"/>
                                        <geom name="left_fr3v2_link7_collision" class="collision"
                                          mesh="link7_coll"/>
                                        <geom mesh="link7_0" material="white" class="visual"/>
                                        <geom mesh="link7_1" material="black" class="visual"/>
                                        <geom mesh="link7_2" material="black" class="visual"/>
                                        <geom mesh="link7_3" material="white" class="visual"/>
                                        <geom mesh="link7_4" material="gray" class="visual"/>
                                        <geom mesh="link7_5" material="white" class="visual"/>
                                        <geom mesh="link7_6" material="white" class="visual"/>
                                        <site name="left_attachment_site" pos="0 0 0.107"/>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>

                    <!-- ==================== Right Arm ==================== -->
                    <body name="fr3_duo_mount_right" pos="0 -0.05018 0"
                      quat="0.867337 0.435079 0.023169 0.240615">
                      <body name="right_base">
                        <body name="right_fr3v2_link0">
                          <inertial pos="-0.0172 0.0004 0.0745" quat="0.661377 -0.250161 -0.250161 0.661377"
                            mass="2.3966" diaginertia="0.0115 0.0107656 0.00673444"/>
                          <geom mesh="link0_0" material="red" class="visual"/>
                          <geom mesh="link0_1" material="white" class="visual"/>
                          <geom mesh="link0_2" material="black" class="visual"/>
                          <geom mesh="link0_3" material="black" class="visual"/>
                          <geom mesh="link0_4" material="white" class="visual"/>
                          <geom mesh="link0_5" material="gray" class="visual"/>
                          <geom name="right_fr3v2_link0_collision" mesh="link0_coll" class="collision"/>
                          <body name="right_fr3v2_link1" pos="0 0 0.333">
                            <inertial pos="-0.00458 0.027016 -0.0618"
                              quat="0.989811 0.110789 0.00992127 0.0888923" mass="2.4377"
                              diaginertia="0.0233003 0.0222611 0.00463865"/>
                            <joint name="right_fr3v2_joint1" axis="0 0 1" range="-2.90074 2.90074"
                              actuatorfrcrange="-87 87"/>
                            <geom name="right_fr3v2_link1_collision" class="collision" mesh="link1_coll"/>
                            <geom mesh="link1_3" material="white" class="visual"/>
                            <body name="right_fr3v2_link2" quat="0.707107 -0.707107 0 0">
                              <inertial pos="-0.01063 -0.184739 -0.010479"
                                quat="0.644329 0.758803 -0.0323054 0.0895283" mass="2.2375"
                                diaginertia="0.0192001 0.0173406 0.0052593"/>
                              <joint name="right_fr3v2_joint2" axis="0 0 1" range="-1.83609 1.83609"
                                actuatorfrcrange="-87 87"/>
                              <geom name="right_fr3v2_link2_collision" class="collision" mesh="link2_coll"/>
                              <geom mesh="link2_3" material="white" class="visual"/>
                              <body name="right_fr3v2_link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
                                <inertial pos="0.091995 0.023003 0.047348"
                                  quat="0.877348 -0.0280595 -0.265819 0.398514" mass="2.19638"
                                  diaginertia="0.0146052 0.0104212 0.00447362"/>
                                <joint name="right_fr3v2_joint3" axis="0 0 1" range="-2.90074 2.90074"
                                  actuatorfrcrange="-87 87"/>
                                <geom name="right_fr3v2_link3_collision" class="collision" mesh="link3_coll"/>
                                <geom mesh="link3_3" material="white" class="visual"/>
                                <body name="right_fr3v2_link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
                                  <inertial pos="-0.084334 0.096836 0.006248"
                                    quat="0.725019 0.567552 -0.379628 -0.0900828" mass="2.18642"
                                    diaginertia="0.0126388 0.00973606 0.00442618"/>
                                  <joint name="right_fr3v2_joint4" axis="0 0 1" range="-3.07702 -0.116937"
                                    actuatorfrcrange="-87 87"/>
                                  <geom name="right_fr3v2_link4_collision" class="collision" mesh="link4_coll"/>
                                  <geom mesh="link4_3" material="white" class="visual"/>
                                  <body name="right_fr3v2_link5" pos="-0.0825 0.384 0"
                                    quat="0.707107 -0.707107 0 0">
                                    <inertial pos="3.9e-05 0.011821 -0.054936"
                                      quat="0.993747 -0.0901363 0.0101557 0.0651102" mass="2.19078"
                                      diaginertia="0.0318998 0.0305191 0.0038801"/>
                                    <joint name="right_fr3v2_joint5" axis="0 0 1" range="-2.8763 2.8763"
                                      actuatorfrcrange="-12 12"/>
                                    <geom name="right_fr3v2_link5_collision" class="collision" mesh="link5_coll"/>
                                    <geom mesh="link5_3" material="white" class="visual"/>
                                    <geom mesh="link5_4" material="black" class="visual"/>
                                    <body name="right_fr3v2_link6" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.069627 -0.016716 -0.037235"
                                        quat="-0.141552 0.574736 0.130817 0.795317" mass="1.58358"
                                        diaginertia="0.0047496 0.0041461 0.0024043"/>
                                      <joint name="right_fr3v2_joint6" axis="0 0 1" range="0.439823 4.62163"
                                        actuatorfrcrange="-12 12"/>
                                      <geom name="right_fr3v2_link6_collision" class="collision" mesh="link6_coll"/>
                                      <geom mesh="link6_0" material="white" class="visual"/>
                                      <geom mesh="link6_1" material="gray" class="visual"/>
                                      <geom mesh="link6_2" material="white" class="visual"/>
                                      <geom mesh="link6_3" material="white" class="visual"/>
                                      <geom mesh="link6_4" material="button_green" class="visual"/>
                                      <geom mesh="link6_5" material="button_red" class="visual"/>
                                      <geom mesh="link6_6" material="gray" class="visual"/>
                                      <geom mesh="link6_7" material="white" class="visual"/>
                                      <geom mesh="link6_8" material="button_blue" class="visual"/>
                                      <geom mesh="link6_9" material="black" class="visual"/>
                                      <body name="right_fr3v2_link7" pos="0.088 0 0"
                                        quat="0.707107 0.707107 0 0">
                                        <inertial pos="-0.014555 0.00923 0.065858"
                                          quat="0.70836 0.00347393 0.0424735 0.704564" mass="0.698686"
                                          diaginertia="0.00110022 0.000899844 0.000699938"/>
                                        <joint name="right_fr3v2_joint7" axis="0 0 1" range="-3.05083 3.05083"
                                          actuatorfrcrange="-12 12"/>
                                        <geom name="right_fr3v2_link7_collision" class="collision"
                                          mesh="link7_coll"/>
                                        <geom mesh="link7_0" material="white" class="visual"/>
                                        <geom mesh="link7_1" material="black" class="visual"/>
                                        <geom mesh="link7_2" material="black" class="visual"/>
                                        <geom mesh="link7_3" material="white" class="visual"/>
                                        <geom mesh="link7_4" material="gray" class="visual"/>
                                        <geom mesh="link7_5" material="white" class="visual"/>
                                        <geom mesh="link7_6" material="white" class="visual"/>
                                        <site name="right_attachment_site" pos="0 0 0.107"/>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>

                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Mobile base actuators -->
    <position class="mobile_fr3_duo_v0_2" name="planar_x" joint="planar_x" kp="5000" kv="500"/>
    <position class="mobile_fr3_duo_v0_2" name="planar_y" joint="planar_y" kp="5000" kv="500"/>
    <position class="mobile_fr3_duo_v0_2" name="planar_theta" joint="planar_theta" kp="5000" kv="500"/>
    <!-- Spine actuator -->
    <position class="mobile_fr3_duo_v0_2" name="franka_spine_vertical_joint" joint="franka_spine_vertical_joint"
      kp="5000" kv="500"/>
    <!-- Left arm actuators -->
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint1" joint="left_fr3v2_joint1" kp="4500" kv="450"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint2" joint="left_fr3v2_joint2" kp="4500" kv="450"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint3" joint="left_fr3v2_joint3" kp="3500" kv="350"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint4" joint="left_fr3v2_joint4" kp="3500" kv="350"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint5" joint="left_fr3v2_joint5" kp="2000" kv="200"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint6" joint="left_fr3v2_joint6" kp="2000" kv="200"/>
    <position class="mobile_fr3_duo_v0_2" name="left_fr3v2_joint7" joint="left_fr3v2_joint7" kp="2000" kv="200"/>
    <!-- Right arm actuators -->
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint1" joint="right_fr3v2_joint1" kp="4500" kv="450"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint2" joint="right_fr3v2_joint2" kp="4500" kv="450"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint3" joint="right_fr3v2_joint3" kp="3500" kv="350"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint4" joint="right_fr3v2_joint4" kp="3500" kv="350"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint5" joint="right_fr3v2_joint5" kp="2000" kv="200"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint6" joint="right_fr3v2_joint6" kp="2000" kv="200"/>
    <position class="mobile_fr3_duo_v0_2" name="right_fr3v2_joint7" joint="right_fr3v2_joint7" kp="2000" kv="200"/>
  </actuator>

  <contact>
    <exclude body1="left_fr3v2_link0" body2="left_fr3v2_link1"/>
    <exclude body1="right_fr3v2_link0" body2="right_fr3v2_link1"/>
  </contact>

  <keyframe>
    <key name="home"
      qpos="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -1.57079 0 1.57079 -0.7853 0 0 0 -1.57079 0 1.57079 -0.7853"
      ctrl="0 0 0 0 0 0 0 -1.57079 0 1.57079 -0.7853 0 0 0 -1.57079 0 1.57079 -0.7853"/>
  </keyframe>
</mujoco>
