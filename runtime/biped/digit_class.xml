<mujoco model="digit_class">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast" cone="pyramidal"/>
  <visual><global offwidth="640" offheight="480"/><quality shadowsize="1024"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.6 0.65" rgb2="0.45 0.5 0.55" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>
  <worldbody>
    <light pos="0 -2 4" dir="0 0.4 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" condim="3" friction="1 0.02 0.01"/>
    <body name="torso" pos="0 0 1.04" childclass="robot">
      <freejoint name="base"/>
      <inertial pos="0 0 0.15" mass="18" diaginertia="0.4254 0.3504 0.195"/>
      <geom type="box" size="0.09 0.15 0.2" pos="0 0 0.17" contype="0" conaffinity="0" rgba="0.7 0.7 0.72 1"/>
      <geom type="box" size="0.06 0.13 0.04" pos="0 0 -0.01" contype="0" conaffinity="0" rgba="0.3 0.3 0.35 1"/>
      <site name="imu" pos="0 0 0.1" size="0.01"/>
      <body name="left_hip_roll" pos="0 0.1 -0.05">
        <joint name="left_hip_roll" axis="1 0 0" range="-25 25" armature="0.08" damping="0.5"/>
        <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.00096 0.00096 0.00096"/>
        <geom type="cylinder" size="0.045 0.04" euler="0 90 0" rgba="0.3 0.3 0.35 1"/>
        <body name="left_hip_yaw" pos="0 0 -0.06">
          <joint name="left_hip_yaw" axis="0 0 1" range="-40 40" armature="0.05" damping="0.5"/>
          <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.00096 0.00096 0.00096"/>
          <geom type="cylinder" size="0.04 0.03" rgba="0.3 0.3 0.35 1"/>
          <body name="left_hip_pitch" pos="0 0 -0.06">
            <joint name="left_hip_pitch" axis="0 1 0" range="-90 60" armature="0.12" damping="0.5"/>
            <inertial pos="0 0 -0.05" mass="6.2" diaginertia="0.020667 0.020667 0.01488"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.12" size="0.06" rgba="0.2 0.4 0.7 1"/>
            <body name="left_knee" pos="0 0 -0.12">
              <joint name="left_knee" axis="0 1 0" range="-5 120" armature="0.12" damping="0.5"/>
              <inertial pos="0 0 -0.15" mass="1.2" diaginertia="0.01636 0.01636 0.00072"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.435" size="0.03" rgba="0.25 0.25 0.3 1"/>
              <body name="left_tarsus" pos="0 0 -0.435">
                <joint name="left_tarsus" axis="0 1 0" range="-120 5" armature="0.01" damping="0.5"/>
                <inertial pos="0 0 -0.18" mass="0.8" diaginertia="0.010773 0.010773 0.000213"/>
                <geom type="capsule" fromto="0 0 0 0 0 -0.41" size="0.022" rgba="0.2 0.4 0.7 1"/>
                <body name="left_toe_pitch" pos="0 0 -0.41">
                  <joint name="left_toe_pitch" axis="0 1 0" range="-60 60" armature="0.02" damping="0.5"/>
                  <inertial pos="0 0 0" mass="0.1" diaginertia="0.000027 0.000027 0.000027"/>
                  <body name="left_foot" pos="0 0 0">
                    <joint name="left_toe_roll" axis="1 0 0" range="-35 35" armature="0.02" damping="0.5"/>
                    <inertial pos="0.02 0 -0.0325" mass="0.5" diaginertia="0.000443 0.002043 0.002433"/>
                    <geom name="left_foot" type="box" size="0.11 0.05 0.0125" pos="0.02 0 -0.0325" contype="1" conaffinity="1" condim="3" friction="1 0.02 0.01" rgba="0.15 0.15 0.15 1"/>
                    <site name="left_sole" type="box" size="0.11 0.05 0.01" pos="0.02 0 -0.045" rgba="0 0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_roll" pos="0 -0.1 -0.05">
        <joint name="right_hip_roll" axis="1 0 0" range="-25 25" armature="0.08" damping="0.5"/>
        <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.00096 0.00096 0.00096"/>
        <geom type="cylinder" size="0.045 0.04" euler="0 90 0" rgba="0.3 0.3 0.35 1"/>
        <body name="right_hip_yaw" pos="0 0 -0.06">
          <joint name="right_hip_yaw" axis="0 0 1" range="-40 40" armature="0.05" damping="0.5"/>
          <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.00096 0.00096 0.00096"/>
          <geom type="cylinder" size="0.04 0.03" rgba="0.3 0.3 0.35 1"/>
          <body name="right_hip_pitch" pos="0 0 -0.06">
            <joint name="right_hip_pitch" axis="0 1 0" range="-90 60" armature="0.12" damping="0.5"/>
            <inertial pos="0 0 -0.05" mass="6.2" diaginertia="0.020667 0.020667 0.01488"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.12" size="0.06" rgba="0.2 0.4 0.7 1"/>
            <body name="right_knee" pos="0 0 -0.12">
              <joint name="right_knee" axis="0 1 0" range="-5 120" armature="0.12" damping="0.5"/>
              <inertial pos="0 0 -0.15" mass="1.2" diaginertia="0.01636 0.01636 0.00072"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.435" size="0.03" rgba="0.25 0.25 0.3 1"/>
              <body name="right_tarsus" pos="0 0 -0.435">
                <joint name="right_tarsus" axis="0 1 0" range="-120 5" armature="0.01" damping="0.5"/>
                <inertial pos="0 0 -0.18" mass="0.8" diaginertia="0.010773 0.010773 0.000213"/>
                <geom type="capsule" fromto="0 0 0 0 0 -0.41" size="0.022" rgba="0.2 0.4 0.7 1"/>
                <body name="right_toe_pitch" pos="0 0 -0.41">
                  <joint name="right_toe_pitch" axis="0 1 0" range="-60 60" armature="0.02" damping="0.5"/>
                  <inertial pos="0 0 0" mass="0.1" diaginertia="0.000027 0.000027 0.000027"/>
                  <body name="right_foot" pos="0 0 0">
                    <joint name="right_toe_roll" axis="1 0 0" range="-35 35" armature="0.02" damping="0.5"/>
                    <inertial pos="0.02 0 -0.0325" mass="0.5" diaginertia="0.000443 0.002043 0.002433"/>
                    <geom name="right_foot" type="box" size="0.11 0.05 0.0125" pos="0.02 0 -0.0325" contype="1" conaffinity="1" condim="3" friction="1 0.02 0.01" rgba="0.15 0.15 0.15 1"/>
                    <site name="right_sole" type="box" size="0.11 0.05 0.01" pos="0.02 0 -0.045" rgba="0 0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="left_shoulder_roll" pos="-0.01 0.2 0.32">
        <joint name="left_shoulder_roll" axis="1 0 0" range="-75 75" armature="0.05" damping="0.5"/>
        <inertial pos="0 0 0" mass="0.6" diaginertia="0.00036 0.00036 0.00036"/>
        <geom type="sphere" size="0.045" rgba="0.3 0.3 0.35 1"/>
        <body name="left_shoulder_pitch" pos="0 0.03 0">
          <joint name="left_shoulder_pitch" axis="0 1 0" range="-145 145" armature="0.05" damping="0.5"/>
          <inertial pos="0 0 -0.1" mass="1.4" diaginertia="0.00714 0.00714 0.00084"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.035" rgba="0.2 0.4 0.7 1"/>
          <body name="left_shoulder_yaw" pos="0 0 -0.2">
            <joint name="left_shoulder_yaw" axis="0 0 1" range="-100 100" armature="0.03" damping="0.5"/>
            <inertial pos="0 0 -0.04" mass="1" diaginertia="0.001133 0.001133 0.0006"/>
            <geom type="cylinder" size="0.035 0.04" pos="0 0 -0.04" rgba="0.3 0.3 0.35 1"/>
            <body name="left_elbow" pos="0 0 -0.09">
              <joint name="left_elbow" axis="0 1 0" range="-80 80" armature="0.05" damping="0.5"/>
              <inertial pos="0.1 0 0" mass="1" diaginertia="0.0006 0.0051 0.0051"/>
              <geom type="capsule" fromto="0 0 0 0.24 0 0" size="0.03" rgba="0.2 0.4 0.7 1"/>
            </body>
          </body>
        </body>
      </body>
      <body name="right_shoulder_roll" pos="-0.01 -0.2 0.32">
        <joint name="right_shoulder_roll" axis="1 0 0" range="-75 75" armature="0.05" damping="0.5"/>
        <inertial pos="0 0 0" mass="0.6" diaginertia="0.00036 0.00036 0.00036"/>
        <geom type="sphere" size="0.045" rgba="0.3 0.3 0.35 1"/>
        <body name="right_shoulder_pitch" pos="0 -0.03 0">
          <joint name="right_shoulder_pitch" axis="0 1 0" range="-145 145" armature="0.05" damping="0.5"/>
          <inertial pos="0 0 -0.1" mass="1.4" diaginertia="0.00714 0.00714 0.00084"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.035" rgba="0.2 0.4 0.7 1"/>
          <body name="right_shoulder_yaw" pos="0 0 -0.2">
            <joint name="right_shoulder_yaw" axis="0 0 1" range="-100 100" armature="0.03" damping="0.5"/>
            <inertial pos="0 0 -0.04" mass="1" diaginertia="0.001133 0.001133 0.0006"/>
            <geom type="cylinder" size="0.035 0.04" pos="0 0 -0.04" rgba="0.3 0.3 0.35 1"/>
            <body name="right_elbow" pos="0 0 -0.09">
              <joint name="right_elbow" axis="0 1 0" range="-80 80" armature="0.05" damping="0.5"/>
              <inertial pos="0.1 0 0" mass="1" diaginertia="0.0006 0.0051 0.0051"/>
              <geom type="capsule" fromto="0 0 0 0.24 0 0" size="0.03" rgba="0.2 0.4 0.7 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <default><default class="robot"><geom contype="0" conaffinity="0"/></default></default>
  <contact><exclude body1="left_foot" body2="right_foot"/></contact>
  <custom>
    <numeric name="specc:pelvis_height" data="1.04"/>
    <numeric name="specc:step_width" data="0.22"/>
    <numeric name="specc:sagittal_reach" data="0.6"/>
    <numeric name="specc:lateral_min" data="0.12"/>
    <numeric name="specc:lateral_max" data="0.45"/>
  </custom>
  <equality>
    <joint name="left_tarsus_coupling" joint1="left_tarsus" joint2="left_knee" polycoef="0 -1 0 0 0" solref="0.004 1"/>
    <joint name="right_tarsus_coupling" joint1="right_tarsus" joint2="right_knee" polycoef="0 -1 0 0 0" solref="0.004 1"/>
  </equality>
  <actuator>
    <motor name="left_hip_roll" joint="left_hip_roll" ctrlrange="-116.7 116.7"/>
    <motor name="left_hip_yaw" joint="left_hip_yaw" ctrlrange="-70.1 70.1"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch" ctrlrange="-206.8 206.8"/>
    <motor name="left_knee" joint="left_knee" ctrlrange="-220.9 220.9"/>
    <motor name="left_toe_pitch" joint="left_toe_pitch" ctrlrange="-35.3 35.3"/>
    <motor name="left_toe_roll" joint="left_toe_roll" ctrlrange="-35.3 35.3"/>
    <motor name="right_hip_roll" joint="right_hip_roll" ctrlrange="-116.7 116.7"/>
    <motor name="right_hip_yaw" joint="right_hip_yaw" ctrlrange="-70.1 70.1"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch" ctrlrange="-206.8 206.8"/>
    <motor name="right_knee" joint="right_knee" ctrlrange="-220.9 220.9"/>
    <motor name="right_toe_pitch" joint="right_toe_pitch" ctrlrange="-35.3 35.3"/>
    <motor name="right_toe_roll" joint="right_toe_roll" ctrlrange="-35.3 35.3"/>
    <motor name="left_shoulder_roll" joint="left_shoulder_roll" ctrlrange="-116.7 116.7"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch" ctrlrange="-116.7 116.7"/>
    <motor name="left_shoulder_yaw" joint="left_shoulder_yaw" ctrlrange="-70.1 70.1"/>
    <motor name="left_elbow" joint="left_elbow" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_roll" joint="right_shoulder_roll" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch" ctrlrange="-116.7 116.7"/>
    <motor name="right_shoulder_yaw" joint="right_shoulder_yaw" ctrlrange="-70.1 70.1"/>
    <motor name="right_elbow" joint="right_elbow" ctrlrange="-116.7 116.7"/>
  </actuator>
  <sensor>
    <touch name="left_touch" site="left_sole"/>
    <force name="left_force" site="left_sole"/>
    <touch name="right_touch" site="right_sole"/>
    <force name="right_force" site="right_sole"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_acc" site="imu"/>
  </sensor>
</mujoco>
