<mujoco model="paper-sedan">
  <compiler angle="radian" meshdir="assets" inertiafromgeom="false"/>

  <option timestep="0.0008" tolerance="1e-10" integrator="implicitfast" iterations="50">
    <flag contact="disable"/>
  </option>

  <size nkey="1"/>

  <statistic extent="4" center="3 0 0.5"/>

  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.36 0.36 0.38" rgb2="0.27 0.27 0.29" width="512" height="512"/>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.45 0.62 0.85" rgb2="0.92 0.95 1" width="512" height="3072"/>
    <material name="asphalt" texture="grid" texrepeat="0.5 0.5" texuniform="true"/>
    <mesh name="body_shell" content_type="model/stl" file="body_shell.stl"/>
    <mesh name="tyre_front" content_type="model/stl" file="tyre_341x205.stl"/>
    <mesh name="tyre_rear" content_type="model/stl" file="tyre_312x205.stl"/>
  </asset>

  <worldbody>
    <geom name="road" size="200 10 0.1" type="plane" contype="0" conaffinity="0" material="asphalt"/>
    <site name="road_origin" size="0.01"/>
    <light name="sun" castshadow="false" pos="0 0 20" dir="0.282216 0.188144 -0.940721" type="directional"/>
    <body name="chassis" pos="0 0 0.0558926" quat="0.999994 0 -0.00333699 0">
      <inertial pos="3.15269 -0.0176983 0.610812" quat="0.0218926 0.734718 -0.00172764 0.678017" mass="517" diaginertia="925.781 856.165 311.234"/>
      <joint name="chassis_free" type="free"/>
      <geom name="body_shell" pos="-2.57572e-14 0 -3.77476e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.75 0.12 0.1 0.2" mesh="body_shell"/>
      <site name="chassis_cg" size="0.02" pos="2.856 0 0.48"/>
      <camera name="side" quat="0.760783 0.649007 0 0" pos="2.856 -4.7 1.08" mode="trackcom"/>
      <camera name="three_quarter" quat="0.752473 0.536039 -0.222035 -0.311684" pos="-1.644 -4.5 2.68" mode="trackcom"/>
      <body name="lump_front_left_mount" pos="1.724 -0.452 0.406">
        <inertial pos="0 0 0" mass="45" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_left_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_fl" size="0.008" pos="0.191 0.122 -0.142"/>
        <body name="strut_rod_fl" pos="0.032 -0.13 0.381">
          <inertial pos="-0.00904056 -0.0129151 -0.149169" mass="1.6" diaginertia="0.01 0.01 0.002"/>
          <joint name="strut_top_bush_x_fl" type="slide" stiffness="1500000" damping="600" axis="1 0 0"/>
          <joint name="strut_top_bush_y_fl" type="slide" stiffness="1500000" damping="600" axis="0 1 0"/>
          <joint name="strut_top_bush_z_fl" type="slide" stiffness="1200000" damping="600"/>
          <joint name="strut_top_fl" type="ball"/>
          <geom size="0.012 0.125" pos="-0.0075338 -0.0107626 -0.124308" quat="0.998614 -0.04311 0.030177 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.8 0.8 0.85 1"/>
          <body name="carrier_fl" pos="-0.032 -0.19 -0.531">
            <inertial pos="0 0 0" mass="14.4" diaginertia="0.12 0.12 0.06"/>
            <joint name="strut_fl" type="slide" stiffness="28000" springref="-0.139019" damping="2800" pos="0.004 0.15 0.069" axis="0.0602704 0.0861006 0.994462"/>
            <geom size="0.025 0.15" pos="0.0130406 0.162915 0.218169" quat="0.0526225 0.818097 -0.572668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.3 0.3 0.35 1"/>
            <site name="lower_ball_joint_fl" size="0.008" pos="-0.008 0.034 -0.121"/>
            <site name="tie_rod_outer_fl" size="0.008" pos="0.131 0.069 0.009"/>
            <body name="wheel_fl">
              <inertial pos="0 0 0" mass="10.6267" diaginertia="0.2354 0.2208 0.2354"/>
              <joint name="wheel_spin_fl" axis="0 -1 0"/>
              <geom name="tyre_shape_fl" quat="0 1 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_front"/>
              <geom name="rim_fl" size="0.146 0.0615" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
              <geom name="spoke_fl_0" size="0.1387 0.0656 0.018" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <geom name="spoke_fl_1" size="0.018 0.0656 0.1387" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <site name="wheel_centre_fl" size="0.01"/>
            </body>
            <body name="ring_fl">
              <inertial pos="0 0 0" mass="8.3733" diaginertia="1e-05 1e-05 1e-05"/>
              <joint name="ring_x_fl" type="slide" stiffness="1.94113e+06" damping="393.482" axis="1 0 0"/>
              <joint name="ring_z_fl" type="slide" stiffness="1.94113e+06" damping="393.482"/>
              <site name="contact_fl" size="0.01" rgba="0.9 0.2 0.2 1"/>
              <body name="belt_fl">
                <inertial pos="0 0 0" mass="0.001" diaginertia="0.3146 0.6292 0.3146"/>
                <joint name="belt_spin_fl" axis="0 -1 0"/>
              </body>
              <body name="patch_fl">
                <inertial pos="0 0 0" mass="0.001" diaginertia="0.0005 0.001 0.0005"/>
                <joint name="patch_spin_fl" axis="0 -1 0"/>
                <site name="patch_centre_fl"/>
              </body>
            </body>
          </body>
        </body>
        <body name="lower_arm_fl" pos="-0.0276246 0.0732847 -0.264967">
          <inertial pos="0.00981232 -0.179642 -0.00301653" mass="3.5" diaginertia="0.02 0.02 0.03"/>
          <joint name="lower_arm_bush_x_fl" type="slide" stiffness="1500000" damping="1000" axis="1 0 0"/>
          <joint name="lower_arm_bush_y_fl" type="slide" stiffness="4000000" damping="2000" axis="0 1 0"/>
          <joint name="lower_arm_bush_z_fl" type="slide" stiffness="2000000" damping="1500"/>
          <joint name="lower_arm_fl" axis="0.998129 0.0540388 0.0286088"/>
          <joint name="lower_arm_bush_cone_fl" stiffness="85943.7" damping="286.479" axis="0.0276563 0.0182932 -0.99945"/>
          <geom size="0.012 0.18319" pos="0.0441246 -0.177785 -0.00203305" quat="0.714785 -0.693059 0.0935534 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <geom size="0.012 0.262896" pos="0.201125 -0.169285 0.00246695" quat="0.718447 -0.502973 0.480471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <site name="lower_ball_joint_arm_fl" size="0.008" pos="0.0196246 -0.359285 -0.00603305"/>
        </body>
      </body>
      <body name="lump_rear_left_mount" pos="4.421 -0.448 0.36">
        <inertial pos="0 0 0" mass="40" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_left_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_rl" size="0.008" pos="0.084 0.125 -0.198"/>
        <site name="lower_lateral_inner_rl" size="0.008" pos="-0.105 0.069 -0.162"/>
        <site name="lower_trailing_inner_rl" size="0.008" pos="-0.266 0.253 -0.174"/>
        <site name="upper_lateral_inner_rl" size="0.008" pos="0.203 -0.094 0.275"/>
        <site name="upper_trailing_inner_rl" size="0.008" pos="-0.071 -0.113 0.26"/>
        <site name="spring_upper_rl" size="0.008" pos="-0.001 -0.152 0.2"/>
        <body name="carrier_rl" pos="0 -0.32 -0.15">
          <inertial pos="0 0 0" mass="13" diaginertia="0.1 0.1 0.05"/>
          <joint name="carrier_x_rl" type="slide" axis="1 0 0"/>
          <joint name="carrier_y_rl" type="slide" axis="0 1 0"/>
          <joint name="carrier_z_rl" type="slide"/>
          <joint name="carrier_rot_rl" type="ball"/>
          <site name="tie_rod_outer_rl" size="0.008" pos="0.084 0.044 -0.067"/>
          <site name="lower_lateral_outer_rl" size="0.008" pos="-0.075 0.089 -0.02"/>
          <site name="lower_trailing_outer_rl" size="0.008" pos="-0.034 0.058 -0.096"/>
          <site name="upper_lateral_outer_rl" size="0.008" pos="0.013 0.003 0.434"/>
          <site name="upper_trailing_outer_rl" size="0.008" pos="0.01 0.003 0.401"/>
          <site name="spring_lower_rl" size="0.008" pos="-0.001 0.108 -0.05"/>
          <body name="wheel_rl">
            <inertial pos="0 0 0" mass="10.3388" diaginertia="0.25905 0.3181 0.25905"/>
            <joint name="wheel_spin_rl" axis="0 -1 0"/>
            <geom name="tyre_shape_rl" quat="0 1 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_rear"/>
            <geom name="rim_rl" size="0.117 0.0615" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
            <geom name="spoke_rl_0" size="0.11115 0.0656 0.018" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <geom name="spoke_rl_1" size="0.018 0.0656 0.11115" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <site name="wheel_centre_rl" size="0.01"/>
          </body>
          <body name="ring_rl">
            <inertial pos="0 0 0" mass="7.6612" diaginertia="1e-05 1e-05 1e-05"/>
            <joint name="ring_x_rl" type="slide" stiffness="1.77605e+06" damping="360.019" axis="1 0 0"/>
            <joint name="ring_z_rl" type="slide" stiffness="1.77605e+06" damping="360.019"/>
            <site name="contact_rl" size="0.01" rgba="0.9 0.2 0.2 1"/>
            <body name="belt_rl">
              <inertial pos="0 0 0" mass="0.001" diaginertia="0.24095 0.4819 0.24095"/>
              <joint name="belt_spin_rl" axis="0 -1 0"/>
            </body>
            <body name="patch_rl">
              <inertial pos="0 0 0" mass="0.001" diaginertia="0.0005 0.001 0.0005"/>
              <joint name="patch_spin_rl" axis="0 -1 0"/>
              <site name="patch_centre_rl"/>
            </body>
          </body>
        </body>
      </body>
      <body name="lump_front_left_end" pos="1.074 -0.55 0.25">
        <inertial pos="0 0 0" mass="20" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_left_end" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_rear_left_end" pos="5.171 -0.55 0.4">
        <inertial pos="0 0 0" mass="20" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_left_end" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_front_right_mount" pos="1.724 0.452 0.406">
        <inertial pos="0 0 0" mass="45" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_right_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_fr" size="0.008" pos="0.191 -0.122 -0.142"/>
        <body name="strut_rod_fr" pos="0.032 0.13 0.381">
          <inertial pos="-0.00904056 0.0129151 -0.149169" mass="1.6" diaginertia="0.01 0.01 0.002"/>
          <joint name="strut_top_bush_x_fr" type="slide" stiffness="1500000" damping="600" axis="1 0 0"/>
          <joint name="strut_top_bush_y_fr" type="slide" stiffness="1500000" damping="600" axis="0 1 0"/>
          <joint name="strut_top_bush_z_fr" type="slide" stiffness="1200000" damping="600"/>
          <joint name="strut_top_fr" type="ball"/>
          <geom size="0.012 0.125" pos="-0.0075338 0.0107626 -0.124308" quat="0.998614 0.04311 0.030177 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.8 0.8 0.85 1"/>
          <body name="carrier_fr" pos="-0.032 0.19 -0.531">
            <inertial pos="0 0 0" mass="14.4" diaginertia="0.12 0.12 0.06"/>
            <joint name="strut_fr" type="slide" stiffness="28000" springref="-0.139098" damping="2800" pos="0.004 -0.15 0.069" axis="0.0602704 -0.0861006 0.994462"/>
            <geom size="0.025 0.15" pos="0.0130406 -0.162915 0.218169" quat="0.0526225 -0.818097 -0.572668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.3 0.3 0.35 1"/>
            <site name="lower_ball_joint_fr" size="0.008" pos="-0.008 -0.034 -0.121"/>
            <site name="tie_rod_outer_fr" size="0.008" pos="0.131 -0.069 0.009"/>
            <body name="wheel_fr">
              <inertial pos="0 0 0" mass="10.6267" diaginertia="0.2354 0.2208 0.2354"/>
              <joint name="wheel_spin_fr" axis="0 1 0"/>
              <geom name="tyre_shape_fr" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_front"/>
              <geom name="rim_fr" size="0.146 0.0615" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
              <geom name="spoke_fr_0" size="0.1387 0.0656 0.018" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <geom name="spoke_fr_1" size="0.018 0.0656 0.1387" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <site name="wheel_centre_fr" size="0.01"/>
            </body>
            <body name="ring_fr">
              <inertial pos="0 0 0" mass="8.3733" diaginertia="1e-05 1e-05 1e-05"/>
              <joint name="ring_x_fr" type="slide" stiffness="1.94113e+06" damping="393.482" axis="1 0 0"/>
              <joint name="ring_z_fr" type="slide" stiffness="1.94113e+06" damping="393.482"/>
              <site name="contact_fr" size="0.01" rgba="0.9 0.2 0.2 1"/>
              <body name="belt_fr">
                <inertial pos="0 0 0" mass="0.001" diaginertia="0.3146 0.6292 0.3146"/>
                <joint name="belt_spin_fr" axis="0 1 0"/>
              </body>
              <body name="patch_fr">
                <inertial pos="0 0 0" mass="0.001" diaginertia="0.0005 0.001 0.0005"/>
                <joint name="patch_spin_fr" axis="0 1 0"/>
                <site name="patch_centre_fr"/>
              </body>
            </body>
          </body>
        </body>
        <body name="lower_arm_fr" pos="-0.0276246 -0.0732847 -0.264967">
          <inertial pos="0.00981232 0.179642 -0.00301653" mass="3.5" diaginertia="0.02 0.02 0.03"/>
          <joint name="lower_arm_bush_x_fr" type="slide" stiffness="1500000" damping="1000" axis="1 0 0"/>
          <joint name="lower_arm_bush_y_fr" type="slide" stiffness="4000000" damping="2000" axis="0 1 0"/>
          <joint name="lower_arm_bush_z_fr" type="slide" stiffness="2000000" damping="1500"/>
          <joint name="lower_arm_fr" axis="0.998129 -0.0540388 0.0286088"/>
          <joint name="lower_arm_bush_cone_fr" stiffness="85943.7" damping="286.479" axis="-0.0276563 0.0182932 0.99945"/>
          <geom size="0.012 0.18319" pos="0.0441246 0.177785 -0.00203305" quat="0.714785 0.693059 0.0935534 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <geom size="0.012 0.262896" pos="0.201125 0.169285 0.00246695" quat="0.718447 0.502973 0.480471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <site name="lower_ball_joint_arm_fr" size="0.008" pos="0.0196246 0.359285 -0.00603305"/>
        </body>
      </body>
      <body name="lump_rear_right_mount" pos="4.421 0.448 0.36">
        <inertial pos="0 0 0" mass="40" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_right_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_rr" size="0.008" pos="0.084 -0.125 -0.198"/>
        <site name="lower_lateral_inner_rr" size="0.008" pos="-0.105 -0.069 -0.162"/>
        <site name="lower_trailing_inner_rr" size="0.008" pos="-0.266 -0.253 -0.174"/>
        <site name="upper_lateral_inner_rr" size="0.008" pos="0.203 0.094 0.275"/>
        <site name="upper_trailing_inner_rr" size="0.008" pos="-0.071 0.113 0.26"/>
        <site name="spring_upper_rr" size="0.008" pos="-0.001 0.152 0.2"/>
        <body name="carrier_rr" pos="0 0.32 -0.15">
          <inertial pos="0 0 0" mass="13" diaginertia="0.1 0.1 0.05"/>
          <joint name="carrier_x_rr" type="slide" axis="1 0 0"/>
          <joint name="carrier_y_rr" type="slide" axis="0 1 0"/>
          <joint name="carrier_z_rr" type="slide"/>
          <joint name="carrier_rot_rr" type="ball"/>
          <site name="tie_rod_outer_rr" size="0.008" pos="0.084 -0.044 -0.067"/>
          <site name="lower_lateral_outer_rr" size="0.008" pos="-0.075 -0.089 -0.02"/>
          <site name="lower_trailing_outer_rr" size="0.008" pos="-0.034 -0.058 -0.096"/>
          <site name="upper_lateral_outer_rr" size="0.008" pos="0.013 -0.003 0.434"/>
          <site name="upper_trailing_outer_rr" size="0.008" pos="0.01 -0.003 0.401"/>
          <site name="spring_lower_rr" size="0.008" pos="-0.001 -0.108 -0.05"/>
          <body name="wheel_rr">
            <inertial pos="0 0 0" mass="10.3388" diaginertia="0.25905 0.3181 0.25905"/>
            <joint name="wheel_spin_rr" axis="0 1 0"/>
            <geom name="tyre_shape_rr" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_rear"/>
            <geom name="rim_rr" size="0.117 0.0615" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
            <geom name="spoke_rr_0" size="0.11115 0.0656 0.018" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <geom name="spoke_rr_1" size="0.018 0.0656 0.11115" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <site name="wheel_centre_rr" size="0.01"/>
          </body>
          <body name="ring_rr">
            <inertial pos="0 0 0" mass="7.6612" diaginertia="1e-05 1e-05 1e-05"/>
            <joint name="ring_x_rr" type="slide" stiffness="1.77605e+06" damping="360.019" axis="1 0 0"/>
            <joint name="ring_z_rr" type="slide" stiffness="1.77605e+06" damping="360.019"/>
            <site name="contact_rr" size="0.01" rgba="0.9 0.2 0.2 1"/>
            <body name="belt_rr">
              <inertial pos="0 0 0" mass="0.001" diaginertia="0.24095 0.4819 0.24095"/>
              <joint name="belt_spin_rr" axis="0 1 0"/>
            </body>
            <body name="patch_rr">
              <inertial pos="0 0 0" mass="0.001" diaginertia="0.0005 0.001 0.0005"/>
              <joint name="patch_spin_rr" axis="0 1 0"/>
              <site name="patch_centre_rr"/>
            </body>
          </body>
        </body>
      </body>
      <body name="lump_front_right_end" pos="1.074 0.55 0.25">
        <inertial pos="0 0 0" mass="20" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_right_end" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_rear_right_end" pos="5.171 0.55 0.4">
        <inertial pos="0 0 0" mass="20" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_right_end" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_engine" pos="1.574 0 0.35">
        <inertial pos="0 0 0" mass="20" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_engine" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_driver" pos="2.8 -0.37 0.43">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_driver" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_driver" size="0.02" rgba="0.1 0.9 0.1 1"/>
        <body name="seat_driver">
          <inertial pos="0 0 0" mass="13" diaginertia="0.001 0.001 0.001"/>
          <joint name="seat_cushion_driver" type="slide" stiffness="80000" springref="0.00698963" damping="500"/>
          <site name="seat_surface_driver" size="0.02" rgba="0.9 0.4 0.1 1"/>
          <body name="occupant_driver">
            <inertial pos="0 0 0" mass="44" diaginertia="0.001 0.001 0.001"/>
            <joint name="occupant_driver" type="slide" stiffness="43426.3" springref="0.00993961" damping="1313.19"/>
          </body>
        </body>
      </body>
      <body name="lump_passenger" pos="2.8 0.37 0.43">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_passenger" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_passenger" size="0.02" rgba="0.1 0.9 0.1 1"/>
        <body name="seat_passenger">
          <inertial pos="0 0 0" mass="13" diaginertia="0.001 0.001 0.001"/>
          <joint name="seat_cushion_passenger" type="slide" stiffness="80000" springref="0.00698963" damping="500"/>
          <site name="seat_surface_passenger" size="0.02" rgba="0.9 0.4 0.1 1"/>
          <body name="occupant_passenger">
            <inertial pos="0 0 0" mass="44" diaginertia="0.001 0.001 0.001"/>
            <joint name="occupant_passenger" type="slide" stiffness="43426.3" springref="0.00993961" damping="1313.19"/>
          </body>
        </body>
      </body>
      <body name="lump_vip" pos="3.7 0.37 0.45">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_vip" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_vip" size="0.02" rgba="0.1 0.9 0.1 1"/>
        <body name="seat_vip">
          <inertial pos="0 0 0" mass="13" diaginertia="0.001 0.001 0.001"/>
          <joint name="seat_cushion_vip" type="slide" stiffness="80000" springref="0.00698963" damping="500"/>
          <site name="seat_surface_vip" size="0.02" rgba="0.9 0.4 0.1 1"/>
          <body name="occupant_vip">
            <inertial pos="0 0 0" mass="44" diaginertia="0.001 0.001 0.001"/>
            <joint name="occupant_vip" type="slide" stiffness="43426.3" springref="0.00993961" damping="1313.19"/>
          </body>
        </body>
      </body>
      <body name="lump_rear_left_seat" pos="3.7 -0.37 0.45">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_left_seat" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_floor" pos="2.3 -0.37 0.1">
        <inertial pos="0 0 0" mass="30" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_floor" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_floor" size="0.02" rgba="0.1 0.9 0.1 1"/>
      </body>
      <body name="lump_steering" pos="2.35 -0.37 0.85">
        <inertial pos="0 0 0" mass="12" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_steering" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_steering" size="0.02" rgba="0.1 0.9 0.1 1"/>
      </body>
      <body name="powertrain" pos="1.574 0.02 0.38">
        <inertial pos="0 0 0" quat="0.668619 0.668619 -0.230106 0.230106" mass="180" diaginertia="11.7808 9.71922 7"/>
        <joint name="powertrain_x" type="slide" axis="1 0 0"/>
        <joint name="powertrain_y" type="slide" axis="0 1 0"/>
        <joint name="powertrain_z" type="slide"/>
        <joint name="powertrain_rx" axis="1 0 0"/>
        <joint name="powertrain_ry" axis="0 1 0"/>
        <joint name="powertrain_rz"/>
        <geom name="powertrain_shape" size="0.232737 0.347611 0.25" type="box" contype="0" conaffinity="0" group="1" rgba="0.35 0.37 0.4 1"/>
        <site name="mount_engine_right" size="0.015" pos="-0.014 0.42 0.14" rgba="0.9 0.4 0.1 1"/>
        <site name="mount_gearbox_left" size="0.015" pos="0.016 -0.44 0.12" rgba="0.9 0.4 0.1 1"/>
        <site name="mount_front_roll" size="0.015" pos="-0.334 -0.02 -0.08" rgba="0.9 0.4 0.1 1"/>
        <site name="mount_rear_roll" size="0.015" pos="0.326 -0.02 -0.12" rgba="0.9 0.4 0.1 1"/>
      </body>
    </body>
    <body name="road_anchor_fl" pos="1.72441 -0.772 0" mocap="true">
      <site name="road_anchor_fl" size="0.01" group="5"/>
    </body>
    <body name="road_anchor_fr" pos="1.72441 0.772 0" mocap="true">
      <site name="road_anchor_fr" size="0.01" group="5"/>
    </body>
    <body name="road_anchor_rl" pos="4.42147 -0.768 0" mocap="true">
      <site name="road_anchor_rl" size="0.01" group="5"/>
    </body>
    <body name="road_anchor_rr" pos="4.42147 0.768 0" mocap="true">
      <site name="road_anchor_rr" size="0.01" group="5"/>
    </body>
    <body name="mount_engine_right_z_track" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_engine_right_z_track" type="slide" stiffness="20000" springref="0.00279624" armature="45" damping="4000"/>
    </body>
    <body name="mount_gearbox_left_x_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_x_maxwell_1" type="slide" armature="1e-06" damping="93.4342"/>
    </body>
    <body name="mount_gearbox_left_x_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_x_maxwell_2" type="slide" armature="1e-06" damping="3672.24"/>
    </body>
    <body name="mount_gearbox_left_y_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_y_maxwell_1" type="slide" armature="1e-06" damping="93.4342"/>
    </body>
    <body name="mount_gearbox_left_y_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_y_maxwell_2" type="slide" armature="1e-06" damping="3672.24"/>
    </body>
    <body name="mount_gearbox_left_z_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_z_maxwell_1" type="slide" armature="1e-06" damping="237.832"/>
    </body>
    <body name="mount_gearbox_left_z_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_gearbox_left_z_maxwell_2" type="slide" armature="1e-06" damping="9347.53"/>
    </body>
    <body name="mount_front_roll_x_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_x_maxwell_1" type="slide" armature="1e-06" damping="67.9521"/>
    </body>
    <body name="mount_front_roll_x_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_x_maxwell_2" type="slide" armature="1e-06" damping="2670.72"/>
    </body>
    <body name="mount_front_roll_y_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_y_maxwell_1" type="slide" armature="1e-06" damping="25.482"/>
    </body>
    <body name="mount_front_roll_y_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_y_maxwell_2" type="slide" armature="1e-06" damping="1001.52"/>
    </body>
    <body name="mount_front_roll_z_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_z_maxwell_1" type="slide" armature="1e-06" damping="25.482"/>
    </body>
    <body name="mount_front_roll_z_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_front_roll_z_maxwell_2" type="slide" armature="1e-06" damping="1001.52"/>
    </body>
    <body name="mount_rear_roll_x_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_x_maxwell_1" type="slide" armature="1e-06" damping="127.41"/>
    </body>
    <body name="mount_rear_roll_x_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_x_maxwell_2" type="slide" armature="1e-06" damping="5007.6"/>
    </body>
    <body name="mount_rear_roll_y_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_y_maxwell_1" type="slide" armature="1e-06" damping="25.482"/>
    </body>
    <body name="mount_rear_roll_y_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_y_maxwell_2" type="slide" armature="1e-06" damping="1001.52"/>
    </body>
    <body name="mount_rear_roll_z_maxwell_1" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_z_maxwell_1" type="slide" armature="1e-06" damping="25.482"/>
    </body>
    <body name="mount_rear_roll_z_maxwell_2" gravcomp="1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-12 1e-12 1e-12"/>
      <joint name="mount_rear_roll_z_maxwell_2" type="slide" armature="1e-06" damping="1001.52"/>
    </body>
  </worldbody>

  <tendon>
    <fixed name="body_mode_1" stiffness="19281.7" damping="5.55434" springlength="0">
      <joint joint="flex_front_left_mount" coef="2.01864"/>
      <joint joint="flex_rear_left_mount" coef="-1.87774"/>
      <joint joint="flex_front_left_end" coef="1.64033"/>
      <joint joint="flex_rear_left_end" coef="-1.77636"/>
      <joint joint="flex_front_right_mount" coef="-2.15495"/>
      <joint joint="flex_rear_right_mount" coef="1.84722"/>
      <joint joint="flex_front_right_end" coef="-1.71183"/>
      <joint joint="flex_rear_right_end" coef="1.7737"/>
      <joint joint="flex_engine" coef="-0.031551"/>
      <joint joint="flex_driver" coef="0.160275"/>
      <joint joint="flex_passenger" coef="-0.213399"/>
      <joint joint="flex_vip" coef="0.433559"/>
      <joint joint="flex_rear_left_seat" coef="-0.467778"/>
      <joint joint="flex_floor" coef="0.611032"/>
      <joint joint="flex_steering" coef="0.227665"/>
    </fixed>
    <fixed name="body_mode_2" stiffness="22815.4" damping="6.04191" springlength="0">
      <joint joint="flex_front_left_mount" coef="0.825449"/>
      <joint joint="flex_rear_left_mount" coef="0.646094"/>
      <joint joint="flex_front_left_end" coef="1.79356"/>
      <joint joint="flex_rear_left_end" coef="1.97921"/>
      <joint joint="flex_front_right_mount" coef="0.691424"/>
      <joint joint="flex_rear_right_mount" coef="0.681459"/>
      <joint joint="flex_front_right_end" coef="1.69838"/>
      <joint joint="flex_rear_right_end" coef="2.02712"/>
      <joint joint="flex_engine" coef="0.613684"/>
      <joint joint="flex_driver" coef="-0.977235"/>
      <joint joint="flex_passenger" coef="-1.00659"/>
      <joint joint="flex_vip" coef="-0.737131"/>
      <joint joint="flex_rear_left_seat" coef="-0.734212"/>
      <joint joint="flex_floor" coef="-0.655321"/>
      <joint joint="flex_steering" coef="-0.291558"/>
    </fixed>
    <fixed name="body_mode_3" stiffness="30686.4" damping="7.00701" springlength="0">
      <joint joint="flex_front_left_mount" coef="1.89893"/>
      <joint joint="flex_rear_left_mount" coef="0.00820503"/>
      <joint joint="flex_front_left_end" coef="-1.71937"/>
      <joint joint="flex_rear_left_end" coef="0.145771"/>
      <joint joint="flex_front_right_mount" coef="-2.27886"/>
      <joint joint="flex_rear_right_mount" coef="-0.0096176"/>
      <joint joint="flex_front_right_end" coef="1.71843"/>
      <joint joint="flex_rear_right_end" coef="0.147981"/>
      <joint joint="flex_engine" coef="-0.0686478"/>
      <joint joint="flex_driver" coef="1.66327"/>
      <joint joint="flex_passenger" coef="-1.99938"/>
      <joint joint="flex_vip" coef="-0.0152346"/>
      <joint joint="flex_rear_left_seat" coef="-0.212468"/>
      <joint joint="flex_floor" coef="2.09251"/>
      <joint joint="flex_steering" coef="0.850429"/>
    </fixed>
    <fixed name="body_mode_4" stiffness="49528.7" damping="8.90202" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.83031"/>
      <joint joint="flex_rear_left_mount" coef="-0.18934"/>
      <joint joint="flex_front_left_end" coef="1.08554"/>
      <joint joint="flex_rear_left_end" coef="0.0629136"/>
      <joint joint="flex_front_right_mount" coef="1.73437"/>
      <joint joint="flex_rear_right_mount" coef="0.202093"/>
      <joint joint="flex_front_right_end" coef="-1.09179"/>
      <joint joint="flex_rear_right_end" coef="0.0143856"/>
      <joint joint="flex_engine" coef="-0.0179513"/>
      <joint joint="flex_driver" coef="1.981"/>
      <joint joint="flex_passenger" coef="-2.05817"/>
      <joint joint="flex_vip" coef="-2.18983"/>
      <joint joint="flex_rear_left_seat" coef="2.14195"/>
      <joint joint="flex_floor" coef="0.450276"/>
      <joint joint="flex_steering" coef="0.257372"/>
    </fixed>
    <fixed name="body_mode_5" stiffness="70638.3" damping="10.6311" springlength="0">
      <joint joint="flex_front_left_mount" coef="2.46578"/>
      <joint joint="flex_rear_left_mount" coef="-0.22217"/>
      <joint joint="flex_front_left_end" coef="-0.536406"/>
      <joint joint="flex_rear_left_end" coef="-0.0548075"/>
      <joint joint="flex_front_right_mount" coef="-2.24563"/>
      <joint joint="flex_rear_right_mount" coef="0.24181"/>
      <joint joint="flex_front_right_end" coef="0.52715"/>
      <joint joint="flex_rear_right_end" coef="-0.11233"/>
      <joint joint="flex_engine" coef="0.0387761"/>
      <joint joint="flex_driver" coef="-1.04103"/>
      <joint joint="flex_passenger" coef="1.24803"/>
      <joint joint="flex_vip" coef="-2.49394"/>
      <joint joint="flex_rear_left_seat" coef="2.64067"/>
      <joint joint="flex_floor" coef="-1.21948"/>
      <joint joint="flex_steering" coef="-0.542821"/>
    </fixed>
    <fixed name="body_mode_6" stiffness="90579.7" damping="12.0386" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.6156"/>
      <joint joint="flex_rear_left_mount" coef="-0.0926372"/>
      <joint joint="flex_front_left_end" coef="-1.40858"/>
      <joint joint="flex_rear_left_end" coef="-2.39116"/>
      <joint joint="flex_front_right_mount" coef="1.69831"/>
      <joint joint="flex_rear_right_mount" coef="0.0627763"/>
      <joint joint="flex_front_right_end" coef="1.42406"/>
      <joint joint="flex_rear_right_end" coef="2.32176"/>
      <joint joint="flex_engine" coef="0.0165077"/>
      <joint joint="flex_driver" coef="-0.00236031"/>
      <joint joint="flex_passenger" coef="0.0563497"/>
      <joint joint="flex_vip" coef="-0.501793"/>
      <joint joint="flex_rear_left_seat" coef="0.528025"/>
      <joint joint="flex_floor" coef="-0.405538"/>
      <joint joint="flex_steering" coef="-0.146002"/>
    </fixed>
    <fixed name="body_mode_7" stiffness="127008" damping="14.2553" springlength="0">
      <joint joint="flex_front_left_mount" coef="0.738682"/>
      <joint joint="flex_rear_left_mount" coef="3.96669"/>
      <joint joint="flex_front_left_end" coef="0.66366"/>
      <joint joint="flex_rear_left_end" coef="-0.983589"/>
      <joint joint="flex_front_right_mount" coef="-0.776375"/>
      <joint joint="flex_rear_right_mount" coef="-3.94485"/>
      <joint joint="flex_front_right_end" coef="-0.674848"/>
      <joint joint="flex_rear_right_end" coef="1.01674"/>
      <joint joint="flex_engine" coef="-0.00794497"/>
      <joint joint="flex_driver" coef="-0.0265399"/>
      <joint joint="flex_passenger" coef="0.00713903"/>
      <joint joint="flex_vip" coef="0.0309907"/>
      <joint joint="flex_rear_left_seat" coef="-0.0366027"/>
      <joint joint="flex_floor" coef="0.167999"/>
      <joint joint="flex_steering" coef="0.0591677"/>
    </fixed>
    <fixed name="body_mode_8" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="4.32629"/>
      <joint joint="flex_rear_left_mount" coef="-0.0765707"/>
      <joint joint="flex_front_left_end" coef="-0.909282"/>
      <joint joint="flex_rear_left_end" coef="-0.252593"/>
      <joint joint="flex_front_right_mount" coef="3.86537"/>
      <joint joint="flex_rear_right_mount" coef="-0.112102"/>
      <joint joint="flex_front_right_end" coef="-0.836658"/>
      <joint joint="flex_rear_right_end" coef="-0.248188"/>
      <joint joint="flex_engine" coef="-0.569734"/>
      <joint joint="flex_driver" coef="0.386862"/>
      <joint joint="flex_passenger" coef="-0.62082"/>
      <joint joint="flex_vip" coef="0.214331"/>
      <joint joint="flex_rear_left_seat" coef="-0.178878"/>
      <joint joint="flex_floor" coef="-1.01878"/>
      <joint joint="flex_steering" coef="-0.323304"/>
    </fixed>
    <fixed name="body_mode_9" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="4.7348e-19"/>
      <joint joint="flex_rear_left_mount" coef="3.99944"/>
      <joint joint="flex_front_left_end" coef="-0.190695"/>
      <joint joint="flex_rear_left_end" coef="-0.913474"/>
      <joint joint="flex_front_right_mount" coef="-0.0419304"/>
      <joint joint="flex_rear_right_mount" coef="3.99619"/>
      <joint joint="flex_front_right_end" coef="-0.184078"/>
      <joint joint="flex_rear_right_end" coef="-0.913072"/>
      <joint joint="flex_engine" coef="-0.0761175"/>
      <joint joint="flex_driver" coef="-0.00191658"/>
      <joint joint="flex_passenger" coef="-0.0941666"/>
      <joint joint="flex_vip" coef="-0.261286"/>
      <joint joint="flex_rear_left_seat" coef="-0.297198"/>
      <joint joint="flex_floor" coef="-0.0892813"/>
      <joint joint="flex_steering" coef="-0.0333232"/>
    </fixed>
    <fixed name="body_mode_10" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="1.33871e-16"/>
      <joint joint="flex_rear_left_mount" coef="1.53e-16"/>
      <joint joint="flex_front_left_end" coef="2.16767"/>
      <joint joint="flex_rear_left_end" coef="-1.50407"/>
      <joint joint="flex_front_right_mount" coef="-0.0889361"/>
      <joint joint="flex_rear_right_mount" coef="-0.00677265"/>
      <joint joint="flex_front_right_end" coef="2.18161"/>
      <joint joint="flex_rear_right_end" coef="-1.50323"/>
      <joint joint="flex_engine" coef="-1.28338"/>
      <joint joint="flex_driver" coef="0.500672"/>
      <joint joint="flex_passenger" coef="0.310023"/>
      <joint joint="flex_vip" coef="0.533486"/>
      <joint joint="flex_rear_left_seat" coef="0.458537"/>
      <joint joint="flex_floor" coef="-0.218821"/>
      <joint joint="flex_steering" coef="-0.0367954"/>
    </fixed>
    <fixed name="body_mode_11" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="1.15798e-16"/>
      <joint joint="flex_rear_left_mount" coef="-1.77638e-16"/>
      <joint joint="flex_front_left_end" coef="2.67799e-16"/>
      <joint joint="flex_rear_left_end" coef="1.12388"/>
      <joint joint="flex_front_right_mount" coef="0.121775"/>
      <joint joint="flex_rear_right_mount" coef="0.00972887"/>
      <joint joint="flex_front_right_end" coef="-0.0194641"/>
      <joint joint="flex_rear_right_end" coef="1.12268"/>
      <joint joint="flex_engine" coef="-2.68146"/>
      <joint joint="flex_driver" coef="1.80508"/>
      <joint joint="flex_passenger" coef="2.08682"/>
      <joint joint="flex_vip" coef="0.865696"/>
      <joint joint="flex_rear_left_seat" coef="0.97336"/>
      <joint joint="flex_floor" coef="0.178106"/>
      <joint joint="flex_steering" coef="0.190183"/>
    </fixed>
    <fixed name="body_mode_12" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-4.81522e-16"/>
      <joint joint="flex_rear_left_mount" coef="1.10728e-16"/>
      <joint joint="flex_front_left_end" coef="1.82093e-16"/>
      <joint joint="flex_rear_left_end" coef="1.13647e-16"/>
      <joint joint="flex_front_right_mount" coef="1.63404"/>
      <joint joint="flex_rear_right_mount" coef="0.125816"/>
      <joint joint="flex_front_right_end" coef="-0.257348"/>
      <joint joint="flex_rear_right_end" coef="-0.0155981"/>
      <joint joint="flex_engine" coef="-0.151364"/>
      <joint joint="flex_driver" coef="-2.2382"/>
      <joint joint="flex_passenger" coef="1.32739"/>
      <joint joint="flex_vip" coef="-0.94554"/>
      <joint joint="flex_rear_left_seat" coef="0.446796"/>
      <joint joint="flex_floor" coef="3.65201"/>
      <joint joint="flex_steering" coef="1.09992"/>
    </fixed>
    <fixed name="body_mode_13" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="8.02122e-17"/>
      <joint joint="flex_rear_left_mount" coef="-4.4923e-17"/>
      <joint joint="flex_front_left_end" coef="3.82965e-17"/>
      <joint joint="flex_rear_left_end" coef="-7.0891e-17"/>
      <joint joint="flex_front_right_mount" coef="-1.6645e-16"/>
      <joint joint="flex_rear_right_mount" coef="0.00986103"/>
      <joint joint="flex_front_right_end" coef="-0.00798676"/>
      <joint joint="flex_rear_right_end" coef="-0.00122252"/>
      <joint joint="flex_engine" coef="0.100587"/>
      <joint joint="flex_driver" coef="-0.327772"/>
      <joint joint="flex_passenger" coef="0.120244"/>
      <joint joint="flex_vip" coef="-0.114894"/>
      <joint joint="flex_rear_left_seat" coef="-0.00576768"/>
      <joint joint="flex_floor" coef="-2.63047"/>
      <joint joint="flex_steering" coef="3.02642"/>
    </fixed>
    <fixed name="body_mode_14" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="1.24074e-16"/>
      <joint joint="flex_rear_left_mount" coef="2.82952e-17"/>
      <joint joint="flex_front_left_end" coef="-1.21643e-16"/>
      <joint joint="flex_rear_left_end" coef="2.16436e-16"/>
      <joint joint="flex_front_right_mount" coef="-2.28408e-17"/>
      <joint joint="flex_rear_right_mount" coef="-2.61227e-17"/>
      <joint joint="flex_front_right_end" coef="-2.18441e-16"/>
      <joint joint="flex_rear_right_end" coef="5.74865e-17"/>
      <joint joint="flex_engine" coef="3.07202"/>
      <joint joint="flex_driver" coef="1.80415"/>
      <joint joint="flex_passenger" coef="1.80415"/>
      <joint joint="flex_vip" coef="1.05947"/>
      <joint joint="flex_rear_left_seat" coef="1.05947"/>
      <joint joint="flex_floor" coef="-4.28007e-14"/>
      <joint joint="flex_steering" coef="4.76963e-14"/>
    </fixed>
    <fixed name="body_mode_15" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="4.83927e-17"/>
      <joint joint="flex_rear_left_mount" coef="-4.7419e-18"/>
      <joint joint="flex_front_left_end" coef="7.73792e-17"/>
      <joint joint="flex_rear_left_end" coef="1.53022e-16"/>
      <joint joint="flex_front_right_mount" coef="1.88303e-16"/>
      <joint joint="flex_rear_right_mount" coef="-6.3247e-17"/>
      <joint joint="flex_front_right_end" coef="1.44714e-16"/>
      <joint joint="flex_rear_right_end" coef="1.71855e-16"/>
      <joint joint="flex_engine" coef="1.75191e-16"/>
      <joint joint="flex_driver" coef="1.82598"/>
      <joint joint="flex_passenger" coef="1.82598"/>
      <joint joint="flex_vip" coef="-2.95776"/>
      <joint joint="flex_rear_left_seat" coef="-2.95776"/>
      <joint joint="flex_floor" coef="4.80921e-14"/>
      <joint joint="flex_steering" coef="-5.37115e-14"/>
    </fixed>
    <spatial name="tie_rod_fl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.414385">
      <site site="tie_rod_inner_fl"/>
      <site site="tie_rod_outer_fl"/>
    </spatial>
    <fixed name="windup_fl" stiffness="113949" damping="27.6331" springlength="0">
      <joint joint="belt_spin_fl" coef="1"/>
      <joint joint="wheel_spin_fl" coef="-1"/>
    </fixed>
    <fixed name="relax_fl" stiffness="97045.4" springlength="0">
      <joint joint="patch_spin_fl" coef="1"/>
      <joint joint="belt_spin_fl" coef="-1"/>
    </fixed>
    <spatial name="tie_rod_fr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.414418">
      <site site="tie_rod_inner_fr"/>
      <site site="tie_rod_outer_fr"/>
    </spatial>
    <fixed name="windup_fr" stiffness="113949" damping="27.6331" springlength="0">
      <joint joint="belt_spin_fr" coef="1"/>
      <joint joint="wheel_spin_fr" coef="-1"/>
    </fixed>
    <fixed name="relax_fr" stiffness="97045.4" springlength="0">
      <joint joint="patch_spin_fr" coef="1"/>
      <joint joint="belt_spin_fr" coef="-1"/>
    </fixed>
    <spatial name="tie_rod_rl" width="0.008" stiffness="3e+06" damping="800" rgba="0.2 0.45 0.85 1" springlength="0.40145">
      <site site="tie_rod_inner_rl"/>
      <site site="tie_rod_outer_rl"/>
    </spatial>
    <spatial name="lower_lateral_rl" width="0.008" stiffness="3.5e+06" damping="1000" rgba="0.2 0.45 0.85 1" springlength="0.301602">
      <site site="lower_lateral_inner_rl"/>
      <site site="lower_lateral_outer_rl"/>
    </spatial>
    <spatial name="lower_trailing_rl" width="0.008" stiffness="2000000" damping="500" rgba="0.2 0.45 0.85 1" springlength="0.569415">
      <site site="lower_trailing_inner_rl"/>
      <site site="lower_trailing_outer_rl"/>
    </spatial>
    <spatial name="upper_lateral_rl" width="0.008" stiffness="3000000" damping="800" rgba="0.2 0.45 0.85 1" springlength="0.293104">
      <site site="upper_lateral_inner_rl"/>
      <site site="upper_lateral_outer_rl"/>
    </spatial>
    <spatial name="upper_trailing_rl" width="0.008" stiffness="2000000" damping="500" rgba="0.2 0.45 0.85 1" springlength="0.219677">
      <site site="upper_trailing_inner_rl"/>
      <site site="upper_trailing_outer_rl"/>
    </spatial>
    <spatial name="spring_rl" width="0.02" stiffness="24000" damping="2400" rgba="0.9 0.6 0.1 1" springlength="0.516846">
      <site site="spring_lower_rl"/>
      <site site="spring_upper_rl"/>
    </spatial>
    <fixed name="windup_rl" stiffness="87272.8" damping="21.164" springlength="0">
      <joint joint="belt_spin_rl" coef="1"/>
      <joint joint="wheel_spin_rl" coef="-1"/>
    </fixed>
    <fixed name="relax_rl" stiffness="92285.2" springlength="0">
      <joint joint="patch_spin_rl" coef="1"/>
      <joint joint="belt_spin_rl" coef="-1"/>
    </fixed>
    <spatial name="tie_rod_rr" width="0.008" stiffness="3e+06" damping="800" rgba="0.2 0.45 0.85 1" springlength="0.40145">
      <site site="tie_rod_inner_rr"/>
      <site site="tie_rod_outer_rr"/>
    </spatial>
    <spatial name="lower_lateral_rr" width="0.008" stiffness="3.5e+06" damping="1000" rgba="0.2 0.45 0.85 1" springlength="0.301602">
      <site site="lower_lateral_inner_rr"/>
      <site site="lower_lateral_outer_rr"/>
    </spatial>
    <spatial name="lower_trailing_rr" width="0.008" stiffness="2000000" damping="500" rgba="0.2 0.45 0.85 1" springlength="0.569415">
      <site site="lower_trailing_inner_rr"/>
      <site site="lower_trailing_outer_rr"/>
    </spatial>
    <spatial name="upper_lateral_rr" width="0.008" stiffness="3000000" damping="800" rgba="0.2 0.45 0.85 1" springlength="0.293104">
      <site site="upper_lateral_inner_rr"/>
      <site site="upper_lateral_outer_rr"/>
    </spatial>
    <spatial name="upper_trailing_rr" width="0.008" stiffness="2000000" damping="500" rgba="0.2 0.45 0.85 1" springlength="0.219677">
      <site site="upper_trailing_inner_rr"/>
      <site site="upper_trailing_outer_rr"/>
    </spatial>
    <spatial name="spring_rr" width="0.02" stiffness="24000" damping="2400" rgba="0.9 0.6 0.1 1" springlength="0.516803">
      <site site="spring_lower_rr"/>
      <site site="spring_upper_rr"/>
    </spatial>
    <fixed name="windup_rr" stiffness="87272.8" damping="21.164" springlength="0">
      <joint joint="belt_spin_rr" coef="1"/>
      <joint joint="wheel_spin_rr" coef="-1"/>
    </fixed>
    <fixed name="relax_rr" stiffness="92285.2" springlength="0">
      <joint joint="patch_spin_rr" coef="1"/>
      <joint joint="belt_spin_rr" coef="-1"/>
    </fixed>
    <fixed name="mount_engine_right_x" stiffness="120000" damping="150" springlength="2.77351e-05">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="0.14"/>
      <joint joint="powertrain_rz" coef="-0.42"/>
    </fixed>
    <fixed name="mount_engine_right_y" stiffness="120000" damping="150" springlength="-1.10463e-05">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.14"/>
      <joint joint="powertrain_rz" coef="-0.014"/>
    </fixed>
    <fixed name="mount_engine_right_z" stiffness="260000" damping="150" springlength="0.00293606">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="0.42"/>
      <joint joint="powertrain_ry" coef="0.014"/>
      <joint joint="flex_front_right_mount" coef="-1"/>
    </fixed>
    <fixed name="mount_engine_right_z_chamber" stiffness="400000" springlength="0.000139812">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="0.42"/>
      <joint joint="powertrain_ry" coef="0.014"/>
      <joint joint="flex_front_right_mount" coef="-1"/>
      <joint joint="mount_engine_right_z_track" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_x" stiffness="110000" springlength="2.53593e-05">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.44"/>
    </fixed>
    <fixed name="mount_gearbox_left_x_maxwell_1" stiffness="37119.5" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.44"/>
      <joint joint="mount_gearbox_left_x_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_x_maxwell_2" stiffness="28588.3" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.44"/>
      <joint joint="mount_gearbox_left_x_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_y" stiffness="110000" springlength="-7.25198e-06">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.016"/>
    </fixed>
    <fixed name="mount_gearbox_left_y_maxwell_1" stiffness="37119.5" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.016"/>
      <joint joint="mount_gearbox_left_y_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_y_maxwell_2" stiffness="28588.3" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.016"/>
      <joint joint="mount_gearbox_left_y_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_z" stiffness="280000" springlength="0.00276933">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.44"/>
      <joint joint="powertrain_ry" coef="-0.016"/>
      <joint joint="flex_front_left_mount" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_z_maxwell_1" stiffness="94486" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.44"/>
      <joint joint="powertrain_ry" coef="-0.016"/>
      <joint joint="flex_front_left_mount" coef="-1"/>
      <joint joint="mount_gearbox_left_z_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_gearbox_left_z_maxwell_2" stiffness="72770.3" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.44"/>
      <joint joint="powertrain_ry" coef="-0.016"/>
      <joint joint="flex_front_left_mount" coef="-1"/>
      <joint joint="mount_gearbox_left_z_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_x" stiffness="80000" springlength="2.48475e-05">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.08"/>
      <joint joint="powertrain_rz" coef="0.02"/>
    </fixed>
    <fixed name="mount_front_roll_x_maxwell_1" stiffness="26996" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.08"/>
      <joint joint="powertrain_rz" coef="0.02"/>
      <joint joint="mount_front_roll_x_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_x_maxwell_2" stiffness="20791.5" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.08"/>
      <joint joint="powertrain_rz" coef="0.02"/>
      <joint joint="mount_front_roll_x_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_y" stiffness="30000" springlength="3.23668e-05">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.08"/>
      <joint joint="powertrain_rz" coef="-0.334"/>
    </fixed>
    <fixed name="mount_front_roll_y_maxwell_1" stiffness="10123.5" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.08"/>
      <joint joint="powertrain_rz" coef="-0.334"/>
      <joint joint="mount_front_roll_y_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_y_maxwell_2" stiffness="7796.82" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.08"/>
      <joint joint="powertrain_rz" coef="-0.334"/>
      <joint joint="mount_front_roll_y_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_z" stiffness="30000" springlength="0.00285343">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="0.334"/>
      <joint joint="flex_engine" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_z_maxwell_1" stiffness="10123.5" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="0.334"/>
      <joint joint="flex_engine" coef="-1"/>
      <joint joint="mount_front_roll_z_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_front_roll_z_maxwell_2" stiffness="7796.82" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="0.334"/>
      <joint joint="flex_engine" coef="-1"/>
      <joint joint="mount_front_roll_z_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_x" stiffness="150000" springlength="2.45286e-05">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.02"/>
    </fixed>
    <fixed name="mount_rear_roll_x_maxwell_1" stiffness="50617.5" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.02"/>
      <joint joint="mount_rear_roll_x_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_x_maxwell_2" stiffness="38984.1" springlength="0">
      <joint joint="powertrain_x" coef="1"/>
      <joint joint="powertrain_ry" coef="-0.12"/>
      <joint joint="powertrain_rz" coef="0.02"/>
      <joint joint="mount_rear_roll_x_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_y" stiffness="30000" springlength="3.84091e-05">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.326"/>
    </fixed>
    <fixed name="mount_rear_roll_y_maxwell_1" stiffness="10123.5" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.326"/>
      <joint joint="mount_rear_roll_y_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_y_maxwell_2" stiffness="7796.82" springlength="0">
      <joint joint="powertrain_y" coef="1"/>
      <joint joint="powertrain_rx" coef="0.12"/>
      <joint joint="powertrain_rz" coef="0.326"/>
      <joint joint="mount_rear_roll_y_maxwell_2" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_z" stiffness="30000" springlength="0.00284817">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="-0.326"/>
      <joint joint="flex_engine" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_z_maxwell_1" stiffness="10123.5" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="-0.326"/>
      <joint joint="flex_engine" coef="-1"/>
      <joint joint="mount_rear_roll_z_maxwell_1" coef="-1"/>
    </fixed>
    <fixed name="mount_rear_roll_z_maxwell_2" stiffness="7796.82" springlength="0">
      <joint joint="powertrain_z" coef="1"/>
      <joint joint="powertrain_rx" coef="-0.02"/>
      <joint joint="powertrain_ry" coef="-0.326"/>
      <joint joint="flex_engine" coef="-1"/>
      <joint joint="mount_rear_roll_z_maxwell_2" coef="-1"/>
    </fixed>
  </tendon>

  <equality>
    <connect name="lower_ball_joint_fl" site1="lower_ball_joint_arm_fl" site2="lower_ball_joint_fl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_fl" tendon1="tie_rod_fl" solref="0.001" solimp="0.9999 0.9999"/>
    <connect name="lower_ball_joint_fr" site1="lower_ball_joint_arm_fr" site2="lower_ball_joint_fr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_fr" tendon1="tie_rod_fr" solref="0.001" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="slip_fl" site="patch_centre_fl" refsite="road_origin" gear="1 0 0 0 -0.33201" biastype="affine" gainprm="0" biasprm="0 0 -7858.26"/>
    <general name="tyre_fl" site="contact_fl" refsite="road_anchor_fl" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="222974" biasprm="76034 -222974 -150"/>
    <general name="slip_fr" site="patch_centre_fr" refsite="road_origin" gear="1 0 0 0 -0.33201" biastype="affine" gainprm="0" biasprm="0 0 -7858.26"/>
    <general name="tyre_fr" site="contact_fr" refsite="road_anchor_fr" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="222974" biasprm="76034 -222974 -150"/>
    <general name="slip_rl" site="patch_centre_rl" refsite="road_origin" gear="1 0 0 0 -0.303631" biastype="affine" gainprm="0" biasprm="0 0 -5322.32"/>
    <general name="tyre_rl" site="contact_rl" refsite="road_anchor_rl" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="225380" biasprm="70318.6 -225380 -150"/>
    <general name="slip_rr" site="patch_centre_rr" refsite="road_origin" gear="1 0 0 0 -0.303631" biastype="affine" gainprm="0" biasprm="0 0 -5322.32"/>
    <general name="tyre_rr" site="contact_rr" refsite="road_anchor_rr" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="225380" biasprm="70318.6 -225380 -150"/>
    <general name="speed" site="chassis_cg" refsite="road_origin" ctrlrange="-70.4444 70.4444" gear="-1" biastype="affine" gainprm="20000" biasprm="0 0 -20000"/>
  </actuator>

  <sensor>
    <framelinvel objtype="site" objname="seat_surface_driver" name="vel_seat_driver"/>
    <framelinvel objtype="site" objname="seat_surface_passenger" name="vel_seat_passenger"/>
    <framelinvel objtype="site" objname="seat_surface_vip" name="vel_seat_vip"/>
    <framelinvel objtype="site" objname="sensor_driver" name="vel_driver"/>
    <framelinvel objtype="site" objname="sensor_floor" name="vel_floor"/>
    <framelinvel objtype="site" objname="sensor_steering" name="vel_steering"/>
    <framelinvel objtype="site" objname="sensor_vip" name="vel_vip"/>
    <framelinvel objtype="site" objname="sensor_passenger" name="vel_passenger"/>
    <framequat objtype="xbody" objname="chassis" name="chassis_quat"/>
    <framelinvel objtype="site" objname="wheel_centre_fl" name="vel_wheel_fl"/>
    <framepos objtype="site" objname="wheel_centre_fl" reftype="xbody" refname="chassis" name="wheel_pos_fl"/>

    <actuatorfrc actuator="tyre_fl" name="tyre_load_fl"/>

    <actuatorfrc actuator="slip_fl" name="slip_force_fl"/>
    <framezaxis objtype="site" objname="road_anchor_fl" name="road_normal_fl"/>
    <jointvel joint="wheel_spin_fl" name="omega_fl"/>
    <framelinvel objtype="site" objname="wheel_centre_fr" name="vel_wheel_fr"/>
    <framepos objtype="site" objname="wheel_centre_fr" reftype="xbody" refname="chassis" name="wheel_pos_fr"/>

    <actuatorfrc actuator="tyre_fr" name="tyre_load_fr"/>

    <actuatorfrc actuator="slip_fr" name="slip_force_fr"/>
    <framezaxis objtype="site" objname="road_anchor_fr" name="road_normal_fr"/>
    <jointvel joint="wheel_spin_fr" name="omega_fr"/>
    <framelinvel objtype="site" objname="wheel_centre_rl" name="vel_wheel_rl"/>
    <framepos objtype="site" objname="wheel_centre_rl" reftype="xbody" refname="chassis" name="wheel_pos_rl"/>

    <actuatorfrc actuator="tyre_rl" name="tyre_load_rl"/>

    <actuatorfrc actuator="slip_rl" name="slip_force_rl"/>
    <framezaxis objtype="site" objname="road_anchor_rl" name="road_normal_rl"/>
    <jointvel joint="wheel_spin_rl" name="omega_rl"/>
    <framelinvel objtype="site" objname="wheel_centre_rr" name="vel_wheel_rr"/>
    <framepos objtype="site" objname="wheel_centre_rr" reftype="xbody" refname="chassis" name="wheel_pos_rr"/>

    <actuatorfrc actuator="tyre_rr" name="tyre_load_rr"/>

    <actuatorfrc actuator="slip_rr" name="slip_force_rr"/>
    <framezaxis objtype="site" objname="road_anchor_rr" name="road_normal_rr"/>
    <jointvel joint="wheel_spin_rr" name="omega_rr"/>
    <framepos objtype="site" objname="lower_ball_joint_arm_fl" name="pos_lower_ball_joint_arm_fl"/>
    <framepos objtype="site" objname="lower_ball_joint_fl" name="pos_lower_ball_joint_fl"/>

    <tendonpos tendon="tie_rod_fl" name="length_tie_rod_fl"/>
    <framepos objtype="site" objname="lower_ball_joint_arm_fr" name="pos_lower_ball_joint_arm_fr"/>
    <framepos objtype="site" objname="lower_ball_joint_fr" name="pos_lower_ball_joint_fr"/>

    <tendonpos tendon="tie_rod_fr" name="length_tie_rod_fr"/>
  </sensor>

  <keyframe>
    <key name="settled" qpos="-4.49704e-09 -5.27268e-09 0.0505797 0.999991 -2.4464e-08 -0.00416173 -3.62884e-09 0.00038876 0.000127701 0.000731611 0.00307278 1 -0.000471148 0.000382976 0.000677361 -0.00368628 -7.82208e-12 1.53487e-05 0.00203104 -7.82208e-12 -7.82208e-12 -9.66855e-05 -0.00024937 -2.02469e-05 0.00107254 0.000830603 0.000451303 -0.000606939 -0.000145481 -0.000451303 1 -0.000425451 0.000505228 0.000356488 -1.83055e-12 1.17768e-05 0.00161042 -1.83055e-12 -1.83055e-12 0.000991197 0.00116924 0.000461838 0.00012769 -0.000731565 0.00307297 1 0.000465325 0.000378007 -0.000676931 -0.00375741 -3.5207e-12 1.53689e-05 0.00203105 -3.5207e-12 -3.5207e-12 -9.66764e-05 0.000249356 -2.03461e-05 -0.00127458 0.000830559 0.000406252 -0.000596906 0.000146556 -0.000406252 1 0.000426051 0.00049697 -0.000349776 -3.83715e-12 1.18034e-05 0.00161042 -3.83715e-12 -3.83715e-12 0.000991804 0.00107169 0.000412092 -0.00032055 2.4212e-07 3.44308e-07 -0.000308699 2.4212e-07 3.44308e-07 -0.000382923 2.4212e-07 3.44308e-07 4.49363e-06 -0.00016701 -0.000189203 -6.36685e-06 6.85851e-06 0.000424963 8.28715e-05 2.97902e-06 -2.03374e-07 -1.9307e-06 -6.09886e-06 -6.09886e-06 -3.08932e-06 -3.08932e-06 -3.07259e-07 -3.07259e-07 -6.60924e-06 -6.60924e-06 1.35562e-05 1.35562e-05 1.22092e-05 1.22092e-05 -6.7284e-06 -6.7284e-06 1.67368e-05 1.67368e-05 1.02431e-05 1.02431e-05"/>
  </keyframe>
</mujoco>
