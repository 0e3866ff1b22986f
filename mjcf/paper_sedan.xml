<mujoco model="paper-sedan">
  <compiler angle="radian" meshdir="assets" inertiafromgeom="false"/>

  <option timestep="0.0005" tolerance="1e-10" iterations="50"/>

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
    <body name="chassis" pos="0 0 0.0559054" quat="0.999994 0 -0.00333328 0">
      <inertial pos="2.99817 0.0207754 0.562079" quat="0.0210222 0.726727 0.0116952 0.686505" mass="748" diaginertia="1168.45 1071.42 354.661"/>
      <joint name="chassis_free" type="free"/>
      <geom name="body_shell" pos="-2.57572e-14 0 -3.77476e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.75 0.12 0.1 0.2" mesh="body_shell"/>
      <site name="chassis_cg" size="0.02" pos="2.856 0 0.48"/>
      <camera name="side" quat="0.760783 0.649007 0 0" pos="2.856 -4.7 1.08" mode="trackcom"/>
      <camera name="three_quarter" quat="0.752473 0.536039 -0.222035 -0.311684" pos="-1.644 -4.5 2.68" mode="trackcom"/>
      <body name="lump_front_left_mount" pos="1.87875 -0.41125 0.3365">
        <inertial pos="0 0 0" mass="45" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_left_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_fl" size="0.008" pos="0.03625 0.08125 -0.0725"/>
        <body name="strut_rod_fl" pos="-0.12275 -0.17075 0.4505">
          <inertial pos="-0.00904056 -0.0129151 -0.149169" mass="1.6" diaginertia="0.01 0.01 0.002"/>
          <joint name="strut_top_fl" type="ball"/>
          <geom size="0.012 0.125" pos="-0.0075338 -0.0107626 -0.124308" quat="0.998614 -0.04311 0.030177 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.8 0.8 0.85 1"/>
          <body name="carrier_fl" pos="-0.032 -0.19 -0.531">
            <inertial pos="0 0 0" mass="14.4" diaginertia="0.12 0.12 0.06"/>
            <joint name="strut_fl" type="slide" stiffness="28000" springref="-0.135485" damping="2800" pos="0.004 0.15 0.069" axis="0.0602704 0.0861006 0.994462"/>
            <geom size="0.025 0.15" pos="0.0130406 0.162915 0.218169" quat="0.0526225 0.818097 -0.572668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.3 0.3 0.35 1"/>
            <site name="lower_ball_joint_fl" size="0.008" pos="-0.008 0.034 -0.121"/>
            <site name="tie_rod_outer_fl" size="0.008" pos="0.131 0.069 0.009"/>
            <site name="contact_fl" size="0.01" pos="0 0 -0.3234" rgba="0.9 0.2 0.2 1"/>
            <body name="wheel_fl">
              <inertial pos="0 0 0" mass="19" diaginertia="0.55 0.85 0.55"/>
              <joint name="wheel_spin_fl" axis="0 -1 0"/>
              <geom name="tyre_shape_fl" quat="0 1 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_front"/>
              <geom name="rim_fl" size="0.146 0.0615" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
              <geom name="spoke_fl_0" size="0.1387 0.0656 0.018" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <geom name="spoke_fl_1" size="0.018 0.0656 0.1387" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <site name="wheel_centre_fl" size="0.01"/>
            </body>
          </body>
        </body>
        <body name="lower_arm_fl" pos="-0.182375 0.0325347 -0.195467">
          <inertial pos="0.00981232 -0.179642 -0.00301653" mass="3.5" diaginertia="0.02 0.02 0.03"/>
          <joint name="lower_arm_fl" axis="0.998129 0.0540388 0.0286088"/>
          <geom size="0.012 0.18319" pos="0.0441246 -0.177785 -0.00203305" quat="0.714785 -0.693059 0.0935534 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <geom size="0.012 0.262896" pos="0.201125 -0.169285 0.00246695" quat="0.718447 -0.502973 0.480471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <site name="lower_ball_joint_arm_fl" size="0.008" pos="0.0196246 -0.359285 -0.00603305"/>
        </body>
      </body>
      <body name="lump_rear_left_mount" pos="4.395 -0.433333 0.3935">
        <inertial pos="0 0 0" mass="40" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_left_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_rl" size="0.008" pos="0.11 0.110333 -0.2315"/>
        <site name="lower_lateral_inner_rl" size="0.008" pos="-0.079 0.0543333 -0.1955"/>
        <site name="lower_trailing_inner_rl" size="0.008" pos="-0.24 0.238333 -0.2075"/>
        <site name="upper_lateral_inner_rl" size="0.008" pos="0.229 -0.108667 0.2415"/>
        <site name="upper_trailing_inner_rl" size="0.008" pos="-0.045 -0.127667 0.2265"/>
        <site name="spring_upper_rl" size="0.008" pos="0.025 -0.166667 0.1665"/>
        <body name="carrier_rl" pos="0.026 -0.334667 -0.1835">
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
          <site name="contact_rl" size="0.01" pos="0 0 -0.2954" rgba="0.9 0.2 0.2 1"/>
          <body name="wheel_rl">
            <inertial pos="0 0 0" mass="18" diaginertia="0.5 0.8 0.5"/>
            <joint name="wheel_spin_rl" axis="0 -1 0"/>
            <geom name="tyre_shape_rl" quat="0 1 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_rear"/>
            <geom name="rim_rl" size="0.117 0.0615" quat="0.707107 0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
            <geom name="spoke_rl_0" size="0.11115 0.0656 0.018" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <geom name="spoke_rl_1" size="0.018 0.0656 0.11115" quat="0 1 0 0" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <site name="wheel_centre_rl" size="0.01"/>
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
      <body name="lump_front_right_mount" pos="1.87875 0.41125 0.3365">
        <inertial pos="0 0 0" mass="45" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_front_right_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_fr" size="0.008" pos="0.03625 -0.08125 -0.0725"/>
        <body name="strut_rod_fr" pos="-0.12275 0.17075 0.4505">
          <inertial pos="-0.00904056 0.0129151 -0.149169" mass="1.6" diaginertia="0.01 0.01 0.002"/>
          <joint name="strut_top_fr" type="ball"/>
          <geom size="0.012 0.125" pos="-0.0075338 0.0107626 -0.124308" quat="0.998614 0.04311 0.030177 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.8 0.8 0.85 1"/>
          <body name="carrier_fr" pos="-0.032 0.19 -0.531">
            <inertial pos="0 0 0" mass="14.4" diaginertia="0.12 0.12 0.06"/>
            <joint name="strut_fr" type="slide" stiffness="28000" springref="-0.135537" damping="2800" pos="0.004 -0.15 0.069" axis="0.0602704 -0.0861006 0.994462"/>
            <geom size="0.025 0.15" pos="0.0130406 -0.162915 0.218169" quat="0.0526225 -0.818097 -0.572668 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.3 0.3 0.35 1"/>
            <site name="lower_ball_joint_fr" size="0.008" pos="-0.008 -0.034 -0.121"/>
            <site name="tie_rod_outer_fr" size="0.008" pos="0.131 -0.069 0.009"/>
            <site name="contact_fr" size="0.01" pos="0 0 -0.3234" rgba="0.9 0.2 0.2 1"/>
            <body name="wheel_fr">
              <inertial pos="0 0 0" mass="19" diaginertia="0.55 0.85 0.55"/>
              <joint name="wheel_spin_fr" axis="0 1 0"/>
              <geom name="tyre_shape_fr" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_front"/>
              <geom name="rim_fr" size="0.146 0.0615" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
              <geom name="spoke_fr_0" size="0.1387 0.0656 0.018" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <geom name="spoke_fr_1" size="0.018 0.0656 0.1387" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
              <site name="wheel_centre_fr" size="0.01"/>
            </body>
          </body>
        </body>
        <body name="lower_arm_fr" pos="-0.182375 -0.0325347 -0.195467">
          <inertial pos="0.00981232 0.179642 -0.00301653" mass="3.5" diaginertia="0.02 0.02 0.03"/>
          <joint name="lower_arm_fr" axis="0.998129 -0.0540388 0.0286088"/>
          <geom size="0.012 0.18319" pos="0.0441246 0.177785 -0.00203305" quat="0.714785 0.693059 0.0935534 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <geom size="0.012 0.262896" pos="0.201125 0.169285 0.00246695" quat="0.718447 0.502973 0.480471 0" type="capsule" contype="0" conaffinity="0" group="1" rgba="0.2 0.45 0.85 1"/>
          <site name="lower_ball_joint_arm_fr" size="0.008" pos="0.0196246 0.359285 -0.00603305"/>
        </body>
      </body>
      <body name="lump_rear_right_mount" pos="4.395 0.433333 0.3935">
        <inertial pos="0 0 0" mass="40" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_rear_right_mount" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="tie_rod_inner_rr" size="0.008" pos="0.11 -0.110333 -0.2315"/>
        <site name="lower_lateral_inner_rr" size="0.008" pos="-0.079 -0.0543333 -0.1955"/>
        <site name="lower_trailing_inner_rr" size="0.008" pos="-0.24 -0.238333 -0.2075"/>
        <site name="upper_lateral_inner_rr" size="0.008" pos="0.229 0.108667 0.2415"/>
        <site name="upper_trailing_inner_rr" size="0.008" pos="-0.045 0.127667 0.2265"/>
        <site name="spring_upper_rr" size="0.008" pos="0.025 0.166667 0.1665"/>
        <body name="carrier_rr" pos="0.026 0.334667 -0.1835">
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
          <site name="contact_rr" size="0.01" pos="0 0 -0.2954" rgba="0.9 0.2 0.2 1"/>
          <body name="wheel_rr">
            <inertial pos="0 0 0" mass="18" diaginertia="0.5 0.8 0.5"/>
            <joint name="wheel_spin_rr" axis="0 1 0"/>
            <geom name="tyre_shape_rr" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1" mesh="tyre_rear"/>
            <geom name="rim_rr" size="0.117 0.0615" quat="0.707107 -0.707107 0 0" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.72 0.74 0.78 1"/>
            <geom name="spoke_rr_0" size="0.11115 0.0656 0.018" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <geom name="spoke_rr_1" size="0.018 0.0656 0.11115" type="box" contype="0" conaffinity="0" group="1" rgba="0.25 0.26 0.3 1"/>
            <site name="wheel_centre_rr" size="0.01"/>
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
        <inertial pos="0 0 0" mass="140" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_engine" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
      </body>
      <body name="lump_driver" pos="2.8 -0.37 0.43">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_driver" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_driver" size="0.02" rgba="0.1 0.9 0.1 1"/>
      </body>
      <body name="lump_passenger" pos="2.8 0.37 0.43">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_passenger" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_passenger" size="0.02" rgba="0.1 0.9 0.1 1"/>
      </body>
      <body name="lump_vip" pos="3.7 0.37 0.45">
        <inertial pos="0 0 0" mass="25" diaginertia="0.001 0.001 0.001"/>
        <joint name="flex_vip" type="slide"/>
        <geom size="0.03" contype="0" conaffinity="0" group="2" rgba="0.9 0.8 0.2 1"/>
        <site name="sensor_vip" size="0.02" rgba="0.1 0.9 0.1 1"/>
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
    </body>
  </worldbody>

  <tendon>
    <fixed name="body_mode_1" stiffness="19281.7" damping="5.55434" springlength="0">
      <joint joint="flex_front_left_mount" coef="1.72779"/>
      <joint joint="flex_rear_left_mount" coef="-1.8463"/>
      <joint joint="flex_front_left_end" coef="1.73837"/>
      <joint joint="flex_rear_left_end" coef="-1.84939"/>
      <joint joint="flex_front_right_mount" coef="-1.81664"/>
      <joint joint="flex_rear_right_mount" coef="1.81884"/>
      <joint joint="flex_front_right_end" coef="-1.7861"/>
      <joint joint="flex_rear_right_end" coef="1.8436"/>
      <joint joint="flex_engine" coef="-0.149118"/>
      <joint joint="flex_driver" coef="0.18466"/>
      <joint joint="flex_passenger" coef="-0.222232"/>
      <joint joint="flex_vip" coef="0.450148"/>
      <joint joint="flex_rear_left_seat" coef="-0.476205"/>
      <joint joint="flex_floor" coef="0.66217"/>
      <joint joint="flex_steering" coef="0.247245"/>
    </fixed>
    <fixed name="body_mode_2" stiffness="22815.4" damping="6.04191" springlength="0">
      <joint joint="flex_front_left_mount" coef="0.174241"/>
      <joint joint="flex_rear_left_mount" coef="0.618914"/>
      <joint joint="flex_front_left_end" coef="1.65052"/>
      <joint joint="flex_rear_left_end" coef="1.93817"/>
      <joint joint="flex_front_right_mount" coef="0.085892"/>
      <joint joint="flex_rear_right_mount" coef="0.684519"/>
      <joint joint="flex_front_right_end" coef="1.5679"/>
      <joint joint="flex_rear_right_end" coef="2.00884"/>
      <joint joint="flex_engine" coef="3.86377"/>
      <joint joint="flex_driver" coef="-0.922608"/>
      <joint joint="flex_passenger" coef="-0.937782"/>
      <joint joint="flex_vip" coef="-0.647862"/>
      <joint joint="flex_rear_left_seat" coef="-0.661005"/>
      <joint joint="flex_floor" coef="-0.638336"/>
      <joint joint="flex_steering" coef="-0.282356"/>
    </fixed>
    <fixed name="body_mode_3" stiffness="30686.4" damping="7.00701" springlength="0">
      <joint joint="flex_front_left_mount" coef="2.33096"/>
      <joint joint="flex_rear_left_mount" coef="0.00806572"/>
      <joint joint="flex_front_left_end" coef="-1.60581"/>
      <joint joint="flex_rear_left_end" coef="0.12623"/>
      <joint joint="flex_front_right_mount" coef="-2.60723"/>
      <joint joint="flex_rear_right_mount" coef="-0.00888499"/>
      <joint joint="flex_front_right_end" coef="1.67087"/>
      <joint joint="flex_rear_right_end" coef="0.128082"/>
      <joint joint="flex_engine" coef="-0.22607"/>
      <joint joint="flex_driver" coef="1.60174"/>
      <joint joint="flex_passenger" coef="-1.85521"/>
      <joint joint="flex_vip" coef="0.000195594"/>
      <joint joint="flex_rear_left_seat" coef="-0.177338"/>
      <joint joint="flex_floor" coef="2.01595"/>
      <joint joint="flex_steering" coef="0.819004"/>
    </fixed>
    <fixed name="body_mode_4" stiffness="49528.7" damping="8.90202" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.69705"/>
      <joint joint="flex_rear_left_mount" coef="-0.221971"/>
      <joint joint="flex_front_left_end" coef="0.889313"/>
      <joint joint="flex_rear_left_end" coef="0.0521561"/>
      <joint joint="flex_front_right_mount" coef="1.63242"/>
      <joint joint="flex_rear_right_mount" coef="0.220506"/>
      <joint joint="flex_front_right_end" coef="-0.876726"/>
      <joint joint="flex_rear_right_end" coef="0.00378801"/>
      <joint joint="flex_engine" coef="-0.0558026"/>
      <joint joint="flex_driver" coef="2.0206"/>
      <joint joint="flex_passenger" coef="-2.07824"/>
      <joint joint="flex_vip" coef="-2.33731"/>
      <joint joint="flex_rear_left_seat" coef="2.29698"/>
      <joint joint="flex_floor" coef="0.346507"/>
      <joint joint="flex_steering" coef="0.22167"/>
    </fixed>
    <fixed name="body_mode_5" stiffness="70638.3" damping="10.6311" springlength="0">
      <joint joint="flex_front_left_mount" coef="2.50123"/>
      <joint joint="flex_rear_left_mount" coef="-0.235522"/>
      <joint joint="flex_front_left_end" coef="-0.347849"/>
      <joint joint="flex_rear_left_end" coef="-0.0416346"/>
      <joint joint="flex_front_right_mount" coef="-2.3611"/>
      <joint joint="flex_rear_right_mount" coef="0.234355"/>
      <joint joint="flex_front_right_end" coef="0.310284"/>
      <joint joint="flex_rear_right_end" coef="-0.0929979"/>
      <joint joint="flex_engine" coef="0.109577"/>
      <joint joint="flex_driver" coef="-1.39323"/>
      <joint joint="flex_passenger" coef="1.52475"/>
      <joint joint="flex_vip" coef="-2.41464"/>
      <joint joint="flex_rear_left_seat" coef="2.50662"/>
      <joint joint="flex_floor" coef="-1.05298"/>
      <joint joint="flex_steering" coef="-0.508313"/>
    </fixed>
    <fixed name="body_mode_6" stiffness="90579.7" damping="12.0386" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.43012"/>
      <joint joint="flex_rear_left_mount" coef="0.056194"/>
      <joint joint="flex_front_left_end" coef="-1.57655"/>
      <joint joint="flex_rear_left_end" coef="-2.37265"/>
      <joint joint="flex_front_right_mount" coef="1.51245"/>
      <joint joint="flex_rear_right_mount" coef="-0.0534089"/>
      <joint joint="flex_front_right_end" coef="1.56371"/>
      <joint joint="flex_rear_right_end" coef="2.30518"/>
      <joint joint="flex_engine" coef="0.0746659"/>
      <joint joint="flex_driver" coef="-0.0301032"/>
      <joint joint="flex_passenger" coef="0.101438"/>
      <joint joint="flex_vip" coef="-0.500713"/>
      <joint joint="flex_rear_left_seat" coef="0.550532"/>
      <joint joint="flex_floor" coef="-0.476991"/>
      <joint joint="flex_steering" coef="-0.173009"/>
    </fixed>
    <fixed name="body_mode_7" stiffness="127008" damping="14.2553" springlength="0">
      <joint joint="flex_front_left_mount" coef="0.665681"/>
      <joint joint="flex_rear_left_mount" coef="3.9817"/>
      <joint joint="flex_front_left_end" coef="0.763273"/>
      <joint joint="flex_rear_left_end" coef="-0.905055"/>
      <joint joint="flex_front_right_mount" coef="-0.707561"/>
      <joint joint="flex_rear_right_mount" coef="-3.98378"/>
      <joint joint="flex_front_right_end" coef="-0.758405"/>
      <joint joint="flex_rear_right_end" coef="0.937255"/>
      <joint joint="flex_engine" coef="-0.0398315"/>
      <joint joint="flex_driver" coef="-0.0139568"/>
      <joint joint="flex_passenger" coef="-0.0212664"/>
      <joint joint="flex_vip" coef="0.0142445"/>
      <joint joint="flex_rear_left_seat" coef="-0.0388387"/>
      <joint joint="flex_floor" coef="0.206564"/>
      <joint joint="flex_steering" coef="0.0736196"/>
    </fixed>
    <fixed name="body_mode_8" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="4.64935"/>
      <joint joint="flex_rear_left_mount" coef="-0.0128784"/>
      <joint joint="flex_front_left_end" coef="-0.402357"/>
      <joint joint="flex_rear_left_end" coef="-0.0370096"/>
      <joint joint="flex_front_right_mount" coef="4.02705"/>
      <joint joint="flex_rear_right_mount" coef="-0.0467622"/>
      <joint joint="flex_front_right_end" coef="-0.352545"/>
      <joint joint="flex_rear_right_end" coef="-0.0333057"/>
      <joint joint="flex_engine" coef="-1.93411"/>
      <joint joint="flex_driver" coef="0.365237"/>
      <joint joint="flex_passenger" coef="-0.610596"/>
      <joint joint="flex_vip" coef="0.139282"/>
      <joint joint="flex_rear_left_seat" coef="-0.215601"/>
      <joint joint="flex_floor" coef="-1.12011"/>
      <joint joint="flex_steering" coef="-0.360022"/>
    </fixed>
    <fixed name="body_mode_9" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-4.75807e-17"/>
      <joint joint="flex_rear_left_mount" coef="4.05384"/>
      <joint joint="flex_front_left_end" coef="-0.145777"/>
      <joint joint="flex_rear_left_end" coef="-0.82653"/>
      <joint joint="flex_front_right_mount" coef="-0.033456"/>
      <joint joint="flex_rear_right_mount" coef="4.052"/>
      <joint joint="flex_front_right_end" coef="-0.143089"/>
      <joint joint="flex_rear_right_end" coef="-0.82633"/>
      <joint joint="flex_engine" coef="-0.338584"/>
      <joint joint="flex_driver" coef="-0.00322247"/>
      <joint joint="flex_passenger" coef="-0.0562169"/>
      <joint joint="flex_vip" coef="-0.235984"/>
      <joint joint="flex_rear_left_seat" coef="-0.255194"/>
      <joint joint="flex_floor" coef="-0.0570913"/>
      <joint joint="flex_steering" coef="-0.0229525"/>
    </fixed>
    <fixed name="body_mode_10" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.38061e-16"/>
      <joint joint="flex_rear_left_mount" coef="1.42085e-16"/>
      <joint joint="flex_front_left_end" coef="2.50911"/>
      <joint joint="flex_rear_left_end" coef="-1.10945"/>
      <joint joint="flex_front_right_mount" coef="0.024716"/>
      <joint joint="flex_rear_right_mount" coef="0.00142863"/>
      <joint joint="flex_front_right_end" coef="2.50706"/>
      <joint joint="flex_rear_right_end" coef="-1.1096"/>
      <joint joint="flex_engine" coef="-4.96533"/>
      <joint joint="flex_driver" coef="0.382718"/>
      <joint joint="flex_passenger" coef="0.425026"/>
      <joint joint="flex_vip" coef="0.382055"/>
      <joint joint="flex_rear_left_seat" coef="0.397017"/>
      <joint joint="flex_floor" coef="0.0236383"/>
      <joint joint="flex_steering" coef="0.0382844"/>
    </fixed>
    <fixed name="body_mode_11" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-6.95473e-17"/>
      <joint joint="flex_rear_left_mount" coef="1.99841e-16"/>
      <joint joint="flex_front_left_end" coef="-2.04431e-17"/>
      <joint joint="flex_rear_left_end" coef="1.66904"/>
      <joint joint="flex_front_right_mount" coef="0.289831"/>
      <joint joint="flex_rear_right_mount" coef="0.0159867"/>
      <joint joint="flex_front_right_end" coef="-0.0233567"/>
      <joint joint="flex_rear_right_end" coef="1.66729"/>
      <joint joint="flex_engine" coef="-6.87826"/>
      <joint joint="flex_driver" coef="0.917405"/>
      <joint joint="flex_passenger" coef="1.3807"/>
      <joint joint="flex_vip" coef="0.308789"/>
      <joint joint="flex_rear_left_seat" coef="0.476226"/>
      <joint joint="flex_floor" coef="0.469908"/>
      <joint joint="flex_steering" coef="0.22723"/>
    </fixed>
    <fixed name="body_mode_12" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-7.10029e-17"/>
      <joint joint="flex_rear_left_mount" coef="6.29537e-17"/>
      <joint joint="flex_front_left_end" coef="-9.31297e-17"/>
      <joint joint="flex_rear_left_end" coef="2.64925e-17"/>
      <joint joint="flex_front_right_mount" coef="2.06258"/>
      <joint joint="flex_rear_right_mount" coef="0.112152"/>
      <joint joint="flex_front_right_end" coef="-0.164982"/>
      <joint joint="flex_rear_right_end" coef="-0.0122595"/>
      <joint joint="flex_engine" coef="0.0203362"/>
      <joint joint="flex_driver" coef="-2.05431"/>
      <joint joint="flex_passenger" coef="1.17344"/>
      <joint joint="flex_vip" coef="-0.827854"/>
      <joint joint="flex_rear_left_seat" coef="0.346768"/>
      <joint joint="flex_floor" coef="3.75094"/>
      <joint joint="flex_steering" coef="1.14901"/>
    </fixed>
    <fixed name="body_mode_13" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="6.36419e-17"/>
      <joint joint="flex_rear_left_mount" coef="-4.8358e-17"/>
      <joint joint="flex_front_left_end" coef="1.18652e-17"/>
      <joint joint="flex_rear_left_end" coef="2.19245e-17"/>
      <joint joint="flex_front_right_mount" coef="-2.88246e-17"/>
      <joint joint="flex_rear_right_mount" coef="0.0104622"/>
      <joint joint="flex_front_right_end" coef="-0.0079915"/>
      <joint joint="flex_rear_right_end" coef="-0.00114364"/>
      <joint joint="flex_engine" coef="0.186632"/>
      <joint joint="flex_driver" coef="-0.277251"/>
      <joint joint="flex_passenger" coef="0.170969"/>
      <joint joint="flex_vip" coef="-0.0856247"/>
      <joint joint="flex_rear_left_seat" coef="0.0239512"/>
      <joint joint="flex_floor" coef="-2.63176"/>
      <joint joint="flex_steering" coef="3.02776"/>
    </fixed>
    <fixed name="body_mode_14" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="3.86138e-16"/>
      <joint joint="flex_rear_left_mount" coef="-4.04342e-17"/>
      <joint joint="flex_front_left_end" coef="-1.34458e-16"/>
      <joint joint="flex_rear_left_end" coef="-1.06836e-16"/>
      <joint joint="flex_front_right_mount" coef="-1.33317e-16"/>
      <joint joint="flex_rear_right_mount" coef="-9.14576e-17"/>
      <joint joint="flex_front_right_end" coef="6.74455e-17"/>
      <joint joint="flex_rear_right_end" coef="-8.12019e-17"/>
      <joint joint="flex_engine" coef="4.20727"/>
      <joint joint="flex_driver" coef="2.46497"/>
      <joint joint="flex_passenger" coef="2.46497"/>
      <joint joint="flex_vip" coef="1.46053"/>
      <joint joint="flex_rear_left_seat" coef="1.46053"/>
      <joint joint="flex_floor" coef="7.2902e-14"/>
      <joint joint="flex_steering" coef="-8.16224e-14"/>
    </fixed>
    <fixed name="body_mode_15" stiffness="477689" damping="27.646" springlength="0">
      <joint joint="flex_front_left_mount" coef="-1.1064e-16"/>
      <joint joint="flex_rear_left_mount" coef="-9.6967e-17"/>
      <joint joint="flex_front_left_end" coef="5.43397e-17"/>
      <joint joint="flex_rear_left_end" coef="6.28142e-17"/>
      <joint joint="flex_front_right_mount" coef="6.08496e-16"/>
      <joint joint="flex_rear_right_mount" coef="-6.67254e-18"/>
      <joint joint="flex_front_right_end" coef="-2.0485e-16"/>
      <joint joint="flex_rear_right_end" coef="1.3668e-16"/>
      <joint joint="flex_engine" coef="5.74583e-17"/>
      <joint joint="flex_driver" coef="1.83032"/>
      <joint joint="flex_passenger" coef="1.83032"/>
      <joint joint="flex_vip" coef="-2.96479"/>
      <joint joint="flex_rear_left_seat" coef="-2.96479"/>
      <joint joint="flex_floor" coef="4.43951e-15"/>
      <joint joint="flex_steering" coef="-6.30211e-15"/>
    </fixed>
    <spatial name="tie_rod_fl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.412915">
      <site site="tie_rod_inner_fl"/>
      <site site="tie_rod_outer_fl"/>
    </spatial>
    <spatial name="tie_rod_fr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.412937">
      <site site="tie_rod_inner_fr"/>
      <site site="tie_rod_outer_fr"/>
    </spatial>
    <spatial name="tie_rod_rl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.40145">
      <site site="tie_rod_inner_rl"/>
      <site site="tie_rod_outer_rl"/>
    </spatial>
    <spatial name="lower_lateral_rl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.301602">
      <site site="lower_lateral_inner_rl"/>
      <site site="lower_lateral_outer_rl"/>
    </spatial>
    <spatial name="lower_trailing_rl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.569415">
      <site site="lower_trailing_inner_rl"/>
      <site site="lower_trailing_outer_rl"/>
    </spatial>
    <spatial name="upper_lateral_rl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.293104">
      <site site="upper_lateral_inner_rl"/>
      <site site="upper_lateral_outer_rl"/>
    </spatial>
    <spatial name="upper_trailing_rl" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.219677">
      <site site="upper_trailing_inner_rl"/>
      <site site="upper_trailing_outer_rl"/>
    </spatial>
    <spatial name="spring_rl" width="0.02" stiffness="24000" damping="2400" rgba="0.9 0.6 0.1 1" springlength="0.516316">
      <site site="spring_lower_rl"/>
      <site site="spring_upper_rl"/>
    </spatial>
    <spatial name="tie_rod_rr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.40145">
      <site site="tie_rod_inner_rr"/>
      <site site="tie_rod_outer_rr"/>
    </spatial>
    <spatial name="lower_lateral_rr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.301602">
      <site site="lower_lateral_inner_rr"/>
      <site site="lower_lateral_outer_rr"/>
    </spatial>
    <spatial name="lower_trailing_rr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.569415">
      <site site="lower_trailing_inner_rr"/>
      <site site="lower_trailing_outer_rr"/>
    </spatial>
    <spatial name="upper_lateral_rr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.293104">
      <site site="upper_lateral_inner_rr"/>
      <site site="upper_lateral_outer_rr"/>
    </spatial>
    <spatial name="upper_trailing_rr" width="0.008" rgba="0.2 0.45 0.85 1" springlength="0.219677">
      <site site="upper_trailing_inner_rr"/>
      <site site="upper_trailing_outer_rr"/>
    </spatial>
    <spatial name="spring_rr" width="0.02" stiffness="24000" damping="2400" rgba="0.9 0.6 0.1 1" springlength="0.516356">
      <site site="spring_lower_rr"/>
      <site site="spring_upper_rr"/>
    </spatial>
  </tendon>

  <equality>
    <connect name="lower_ball_joint_fl" site1="lower_ball_joint_arm_fl" site2="lower_ball_joint_fl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_fl" tendon1="tie_rod_fl" solref="0.001" solimp="0.9999 0.9999"/>
    <connect name="lower_ball_joint_fr" site1="lower_ball_joint_arm_fr" site2="lower_ball_joint_fr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_fr" tendon1="tie_rod_fr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_rl" tendon1="tie_rod_rl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="lower_lateral_rl" tendon1="lower_lateral_rl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="lower_trailing_rl" tendon1="lower_trailing_rl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="upper_lateral_rl" tendon1="upper_lateral_rl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="upper_trailing_rl" tendon1="upper_trailing_rl" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="tie_rod_rr" tendon1="tie_rod_rr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="lower_lateral_rr" tendon1="lower_lateral_rr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="lower_trailing_rr" tendon1="lower_trailing_rr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="upper_lateral_rr" tendon1="upper_lateral_rr" solref="0.001" solimp="0.9999 0.9999"/>

    <tendon name="upper_trailing_rr" tendon1="upper_trailing_rr" solref="0.001" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="tyre_fl" site="contact_fl" refsite="road_origin" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="200000" biasprm="3520 -200000 -150"/>
    <general name="tyre_fr" site="contact_fr" refsite="road_origin" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="200000" biasprm="3520 -200000 -150"/>
    <general name="tyre_rl" site="contact_rl" refsite="road_origin" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="200000" biasprm="3320 -200000 -150"/>
    <general name="tyre_rr" site="contact_rr" refsite="road_origin" forcelimited="true" forcerange="0 1000000" gear="0 0 1" biastype="affine" gainprm="200000" biasprm="3320 -200000 -150"/>
    <general name="speed" site="chassis_cg" ctrlrange="-60 60" gear="-1" biastype="affine" gainprm="20000" biasprm="0 0 -20000"/>
  </actuator>

  <sensor>
    <framelinvel objtype="site" objname="sensor_driver" name="vel_driver"/>
    <framelinvel objtype="site" objname="sensor_floor" name="vel_floor"/>
    <framelinvel objtype="site" objname="sensor_steering" name="vel_steering"/>
    <framelinvel objtype="site" objname="sensor_vip" name="vel_vip"/>
    <framelinvel objtype="site" objname="sensor_passenger" name="vel_passenger"/>
    <framequat objtype="xbody" objname="chassis" name="chassis_quat"/>
    <framelinvel objtype="site" objname="wheel_centre_fl" name="vel_wheel_fl"/>
    <framepos objtype="site" objname="wheel_centre_fl" reftype="xbody" refname="chassis" name="wheel_pos_fl"/>

    <actuatorfrc actuator="tyre_fl" name="tyre_load_fl"/>
    <framelinvel objtype="site" objname="wheel_centre_fr" name="vel_wheel_fr"/>
    <framepos objtype="site" objname="wheel_centre_fr" reftype="xbody" refname="chassis" name="wheel_pos_fr"/>

    <actuatorfrc actuator="tyre_fr" name="tyre_load_fr"/>
    <framelinvel objtype="site" objname="wheel_centre_rl" name="vel_wheel_rl"/>
    <framepos objtype="site" objname="wheel_centre_rl" reftype="xbody" refname="chassis" name="wheel_pos_rl"/>

    <actuatorfrc actuator="tyre_rl" name="tyre_load_rl"/>
    <framelinvel objtype="site" objname="wheel_centre_rr" name="vel_wheel_rr"/>
    <framepos objtype="site" objname="wheel_centre_rr" reftype="xbody" refname="chassis" name="wheel_pos_rr"/>

    <actuatorfrc actuator="tyre_rr" name="tyre_load_rr"/>
    <framepos objtype="site" objname="lower_ball_joint_arm_fl" name="pos_lower_ball_joint_arm_fl"/>
    <framepos objtype="site" objname="lower_ball_joint_fl" name="pos_lower_ball_joint_fl"/>

    <tendonpos tendon="tie_rod_fl" name="length_tie_rod_fl"/>
    <framepos objtype="site" objname="lower_ball_joint_arm_fr" name="pos_lower_ball_joint_arm_fr"/>
    <framepos objtype="site" objname="lower_ball_joint_fr" name="pos_lower_ball_joint_fr"/>

    <tendonpos tendon="tie_rod_fr" name="length_tie_rod_fr"/>

    <tendonpos tendon="tie_rod_rl" name="length_tie_rod_rl"/>

    <tendonpos tendon="lower_lateral_rl" name="length_lower_lateral_rl"/>

    <tendonpos tendon="lower_trailing_rl" name="length_lower_trailing_rl"/>

    <tendonpos tendon="upper_lateral_rl" name="length_upper_lateral_rl"/>

    <tendonpos tendon="upper_trailing_rl" name="length_upper_trailing_rl"/>

    <tendonpos tendon="tie_rod_rr" name="length_tie_rod_rr"/>

    <tendonpos tendon="lower_lateral_rr" name="length_lower_lateral_rr"/>

    <tendonpos tendon="lower_trailing_rr" name="length_lower_trailing_rr"/>

    <tendonpos tendon="upper_lateral_rr" name="length_upper_lateral_rr"/>

    <tendonpos tendon="upper_trailing_rr" name="length_upper_trailing_rr"/>
  </sensor>

  <keyframe>
    <key name="settled" qpos="0.000891656 -3.14466e-07 0.0500775 0.999991 -2.67346e-07 -0.00421542 1.02542e-08 0.000189847 1 -2.36488e-06 2.07754e-06 2.87798e-07 2.95338e-05 -0.00176015 -8.41717e-05 0.00026279 -5.55626e-05 5.64256e-06 -0.000251114 1 3.3399e-06 4.57175e-05 3.71691e-05 -0.00167287 0.0004168 0.000492004 0.000283251 1 -4.3584e-06 -3.81443e-06 4.37972e-07 -5.46009e-05 0.00177193 -0.000155596 0.00024001 -5.17178e-05 -5.24479e-06 -0.000233719 1 -3.10994e-06 4.25568e-05 -3.45991e-05 0.00167919 0.000396153 0.000444512 0.000175021 -0.000182434 -4.01895e-05 -8.02347e-05 -5.42509e-05 -0.000112106 -0.000123878"/>
  </keyframe>
</mujoco>
