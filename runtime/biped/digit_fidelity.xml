<mujoco model="digit_fidelity">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast" cone="pyramidal"/>
  <visual><global offwidth="640" offheight="480"/><quality shadowsize="1024"/></visual>
  <default>
    <default class="robot"><geom contype="0" conaffinity="0"/></default>
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.6 0.65" rgb2="0.45 0.5 0.55" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>
  <worldbody>
    <light pos="0 -2 4" dir="0 0.4 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" condim="3" friction="1 0.02 0.01"/>
    <body name="base" pos="0 0 1.043598" childclass="robot">
      <freejoint name="base"/>
      <inertial pos="0 0 0.14" mass="18.9" diaginertia="0.44667 0.36792 0.20475"/>
      <geom type="box" size="0.09 0.15 0.2" pos="0 0 0.17" rgba="0.7 0.7 0.72 1"/>
      <geom type="box" size="0.06 0.13 0.04" pos="0 0 -0.01" rgba="0.3 0.3 0.35 1"/>
      <geom type="sphere" size="0.08" pos="0.02 0 0.45" rgba="0.3 0.3 0.35 1"/>
      <site name="imu" pos="0 0 0.1" size="0.01"/>
      <body name="left-hip-roll" pos="0 0.1 -0.05">
        <joint name="left-hip-roll" axis="1 0 0" range="-0.3 0.6" armature="0.173" damping="1"/>
        <inertial pos="0 0 -0.03" mass="0.95" diaginertia="0.001583 0.001583 0.001583"/>
        <geom type="cylinder" size="0.05 0.04" euler="0 90 0" rgba="0.25 0.25 0.3 1"/>
        <body name="left-hip-yaw" pos="0 0 -0.06">
          <joint name="left-hip-yaw" axis="0 0 1" range="-0.6 0.6" armature="0.067" damping="1"/>
          <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.0015 0.0015 0.0015"/>
          <geom type="cylinder" size="0.045 0.03" rgba="0.25 0.25 0.3 1"/>
          <body name="left-hip-pitch" pos="0 0 -0.06">
            <joint name="left-hip-pitch" axis="0 1 0" range="-1.2 1.2" armature="0.12" damping="1"/>
            <inertial pos="0.01 0 -0.031962" mass="5.3" diaginertia="0.022967 0.022967 0.017313"/>
            <geom type="capsule" fromto="0 0 0 0.06 0 -0.103923" size="0.065" rgba="0.2 0.4 0.7 1"/>
            <body name="left-achilles-rod" pos="-0.02 0 -0.083923" zaxis="0.249506 0 0.356331">
              <joint name="left-achilles-rod" type="ball" damping="0.05" armature="0.0005"/>
              <inertial pos="0 0 -0.22185" mass="0.18" diaginertia="0.002953 0.002953 0.00001"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.4437" size="0.008" rgba="0.25 0.25 0.3 1"/>
            </body>
            <body name="left-knee" pos="0.06 0 -0.103923">
              <joint name="left-knee" axis="0 1 0" range="-1 0.9" armature="0.12" damping="1"/>
              <inertial pos="-0.014339 0 -0.020479" mass="0.4" diaginertia="0.000333 0.000333 0.00024"/>
              <geom type="capsule" fromto="0 0 0 -0.028679 0 -0.040958" size="0.035" rgba="0.25 0.25 0.3 1"/>
              <body name="left-shin" pos="-0.028679 0 -0.040958">
                <joint name="left-shin" axis="0 1 0" range="-0.35 0.35" stiffness="6000" damping="3" armature="0.002"/>
                <inertial pos="-0.110413 0 -0.157687" mass="0.75" diaginertia="0.00925 0.00925 0.00045"/>
                <geom type="capsule" fromto="0 0 0 -0.220827 0 -0.315374" size="0.03" rgba="0.25 0.25 0.3 1"/>
                <body name="left-tarsus" pos="-0.220827 0 -0.315374">
                  <joint name="left-tarsus" axis="0 1 0" range="-0.9 0.9" damping="0.1" armature="0.002"/>
                  <inertial pos="0.056985 0 -0.109003" mass="1.2" diaginertia="0.01332 0.01332 0.00072"/>
                  <geom type="capsule" fromto="0 0 0 0.189951 0 -0.363343" size="0.025" rgba="0.2 0.4 0.7 1"/>
                  <body name="left-heel-spring" pos="-0.02 0 0">
                    <joint name="left-heel-spring" axis="0 1 0" range="-0.35 0.35" stiffness="4375" damping="1" armature="0.002"/>
                    <inertial pos="-0.03 0 0.01" mass="0.05" diaginertia="0.000003 0.000028 0.000028"/>
                    <geom type="capsule" fromto="0 0 0 -0.06 0 0.02" size="0.01" rgba="0.25 0.25 0.3 1"/>
                  </body>
                  <body name="left-toe-A" pos="0.027798 0.025 -0.053172">
                    <joint name="left-toe-A" axis="0 1 0" range="-1.2 1.2" armature="0.036" damping="1"/>
                    <inertial pos="-0.017724 0 -0.009266" mass="0.05" diaginertia="0.000003 0.000008 0.000008"/>
                    <geom type="capsule" fromto="0 0 0 -0.035448 0 -0.018532" size="0.008" rgba="0.25 0.25 0.3 1"/>
                    <body name="left-toe-A-rod" pos="-0.035448 0 -0.018532" zaxis="-0.147602 0 0.291639">
                      <joint name="left-toe-A-rod" type="ball" damping="0.05" armature="0.0005"/>
                      <inertial pos="0 0 -0.163432" mass="0.06" diaginertia="0.000534 0.000534 0.00001"/>
                      <geom type="capsule" fromto="0 0 0 0 0 -0.326864" size="0.005" rgba="0.25 0.25 0.3 1"/>
                    </body>
                  </body>
                  <body name="left-toe-B" pos="0.027798 -0.025 -0.053172">
                    <joint name="left-toe-B" axis="0 1 0" range="-1.2 1.2" armature="0.036" damping="1"/>
                    <inertial pos="-0.017724 0 -0.009266" mass="0.05" diaginertia="0.000003 0.000008 0.000008"/>
                    <geom type="capsule" fromto="0 0 0 -0.035448 0 -0.018532" size="0.008" rgba="0.25 0.25 0.3 1"/>
                    <body name="left-toe-B-rod" pos="-0.035448 0 -0.018532" zaxis="-0.147602 0 0.291639">
                      <joint name="left-toe-B-rod" type="ball" damping="0.05" armature="0.0005"/>
                      <inertial pos="0 0 -0.163432" mass="0.06" diaginertia="0.000534 0.000534 0.00001"/>
                      <geom type="capsule" fromto="0 0 0 0 0 -0.326864" size="0.005" rgba="0.25 0.25 0.3 1"/>
                    </body>
                  </body>
                  <body name="left-toe-pitch" pos="0.189951 0 -0.363343">
                    <joint name="left-toe-pitch" axis="0 1 0" range="-0.8 0.8" damping="0.1" armature="0.002"/>
                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.000013 0.000013 0.000013"/>
                    <body name="left-toe-roll" pos="0 0 0">
                      <joint name="left-toe-roll" axis="1 0 0" range="-0.5 0.5" damping="0.1" armature="0.002"/>
                      <inertial pos="0.02 0 -0.04" mass="0.55" diaginertia="0.000445 0.002713 0.003011"/>
                      <geom name="left-foot" type="box" size="0.12 0.045 0.01" pos="0.02 0 -0.04" contype="1" conaffinity="1" condim="3" friction="1 0.02 0.01" rgba="0.15 0.15 0.15 1"/>
                      <site name="left-foot" type="box" size="0.12 0.045 0.002" pos="0.02 0 -0.05" rgba="0 0 0 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right-hip-roll" pos="0 -0.1 -0.05">
        <joint name="right-hip-roll" axis="1 0 0" range="-0.6 0.3" armature="0.173" damping="1"/>
        <inertial pos="0 0 -0.03" mass="0.95" diaginertia="0.001583 0.001583 0.001583"/>
        <geom type="cylinder" size="0.05 0.04" euler="0 90 0" rgba="0.25 0.25 0.3 1"/>
        <body name="right-hip-yaw" pos="0 0 -0.06">
          <joint name="right-hip-yaw" axis="0 0 1" range="-0.6 0.6" armature="0.067" damping="1"/>
          <inertial pos="0 0 -0.03" mass="0.9" diaginertia="0.0015 0.0015 0.0015"/>
          <geom type="cylinder" size="0.045 0.03" rgba="0.25 0.25 0.3 1"/>
          <body name="right-hip-pitch" pos="0 0 -0.06">
            <joint name="right-hip-pitch" axis="0 -1 0" range="-1.2 1.2" armature="0.12" damping="1"/>
            <inertial pos="0.01 0 -0.031962" mass="5.3" diaginertia="0.022967 0.022967 0.017313"/>
            <geom type="capsule" fromto="0 0 0 0.06 0 -0.103923" size="0.065" rgba="0.2 0.4 0.7 1"/>
            <body name="right-achilles-rod" pos="-0.02 0 -0.083923" zaxis="0.249506 0 0.356331">
              <joint name="right-achilles-rod" type="ball" damping="0.05" armature="0.0005"/>
              <inertial pos="0 0 -0.22185" mass="0.18" diaginertia="0.002953 0.002953 0.00001"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.4437" size="0.008" rgba="0.25 0.25 0.3 1"/>
            </body>
            <body name="right-knee" pos="0.06 0 -0.103923">
              <joint name="right-knee" axis="0 -1 0" range="-0.9 1" armature="0.12" damping="1"/>
              <inertial pos="-0.014339 0 -0.020479" mass="0.4" diaginertia="0.000333 0.000333 0.00024"/>
              <geom type="capsule" fromto="0 0 0 -0.028679 0 -0.040958" size="0.035" rgba="0.25 0.25 0.3 1"/>
              <body name="right-shin" pos="-0.028679 0 -0.040958">
                <joint name="right-shin" axis="0 -1 0" range="-0.35 0.35" stiffness="6000" damping="3" armature="0.002"/>
                <inertial pos="-0.110413 0 -0.157687" mass="0.75" diaginertia="0.00925 0.00925 0.00045"/>
                <geom type="capsule" fromto="0 0 0 -0.220827 0 -0.315374" size="0.03" rgba="0.25 0.25 0.3 1"/>
                <body name="right-tarsus" pos="-0.220827 0 -0.315374">
                  <joint name="right-tarsus" axis="0 -1 0" range="-0.9 0.9" damping="0.1" armature="0.002"/>
                  <inertial pos="0.056985 0 -0.109003" mass="1.2" diaginertia="0.01332 0.01332 0.00072"/>
                  <geom type="capsule" fromto="0 0 0 0.189951 0 -0.363343" size="0.025" rgba="0.2 0.4 0.7 1"/>
                  <body name="right-heel-spring" pos="-0.02 0 0">
                    <joint name="right-heel-spring" axis="0 -1 0" range="-0.35 0.35" stiffness="4375" damping="1" armature="0.002"/>
                    <inertial pos="-0.03 0 0.01" mass="0.05" diaginertia="0.000003 0.000028 0.000028"/>
                    <geom type="capsule" fromto="0 0 0 -0.06 0 0.02" size="0.01" rgba="0.25 0.25 0.3 1"/>
                  </body>
                  <body name="right-toe-A" pos="0.027798 -0.025 -0.053172">
                    <joint name="right-toe-A" axis="0 -1 0" range="-1.2 1.2" armature="0.036" damping="1"/>
                    <inertial pos="-0.017724 0 -0.009266" mass="0.05" diaginertia="0.000003 0.000008 0.000008"/>
                    <geom type="capsule" fromto="0 0 0 -0.035448 0 -0.018532" size="0.008" rgba="0.25 0.25 0.3 1"/>
                    <body name="right-toe-A-rod" pos="-0.035448 0 -0.018532" zaxis="-0.147602 0 0.291639">
                      <joint name="right-toe-A-rod" type="ball" damping="0.05" armature="0.0005"/>
                      <inertial pos="0 0 -0.163432" mass="0.06" diaginertia="0.000534 0.000534 0.00001"/>
                      <geom type="capsule" fromto="0 0 0 0 0 -0.326864" size="0.005" rgba="0.25 0.25 0.3 1"/>
                    </body>
                  </body>
                  <body name="right-toe-B" pos="0.027798 0.025 -0.053172">
                    <joint name="right-toe-B" axis="0 -1 0" range="-1.2 1.2" armature="0.036" damping="1"/>
                    <inertial pos="-0.017724 0 -0.009266" mass="0.05" diaginertia="0.000003 0.000008 0.000008"/>
                    <geom type="capsule" fromto="0 0 0 -0.035448 0 -0.018532" size="0.008" rgba="0.25 0.25 0.3 1"/>
                    <body name="right-toe-B-rod" pos="-0.035448 0 -0.018532" zaxis="-0.147602 0 0.291639">
                      <joint name="right-toe-B-rod" type="ball" damping="0.05" armature="0.0005"/>
                      <inertial pos="0 0 -0.163432" mass="0.06" diaginertia="0.000534 0.000534 0.00001"/>
                      <geom type="capsule" fromto="0 0 0 0 0 -0.326864" size="0.005" rgba="0.25 0.25 0.3 1"/>
                    </body>
                  </body>
                  <body name="right-toe-pitch" pos="0.189951 0 -0.363343">
                    <joint name="right-toe-pitch" axis="0 -1 0" range="-0.8 0.8" damping="0.1" armature="0.002"/>
                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.000013 0.000013 0.000013"/>
                    <body name="right-toe-roll" pos="0 0 0">
                      <joint name="right-toe-roll" axis="1 0 0" range="-0.5 0.5" damping="0.1" armature="0.002"/>
                      <inertial pos="0.02 0 -0.04" mass="0.55" diaginertia="0.000445 0.002713 0.003011"/>
                      <geom name="right-foot" type="box" size="0.12 0.045 0.01" pos="0.02 0 -0.04" contype="1" conaffinity="1" condim="3" friction="1 0.02 0.01" rgba="0.15 0.15 0.15 1"/>
                      <site name="right-foot" type="box" size="0.12 0.045 0.002" pos="0.02 0 -0.05" rgba="0 0 0 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="left-shoulder-roll" pos="-0.01 0.2 0.32">
        <joint name="left-shoulder-roll" axis="1 0 0" range="-1.3 1.3" armature="0.173" damping="1"/>
        <inertial pos="0 0 0" mass="0.6" diaginertia="0.00036 0.00036 0.00036"/>
        <geom type="sphere" size="0.045" rgba="0.3 0.3 0.35 1"/>
        <body name="left-shoulder-pitch" pos="0 0.03 0">
          <joint name="left-shoulder-pitch" axis="0 1 0" range="-2.5 2.5" armature="0.067" damping="1"/>
          <inertial pos="0 0 -0.1" mass="1.4" diaginertia="0.00714 0.00714 0.00084"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.035" rgba="0.2 0.4 0.7 1"/>
          <body name="left-shoulder-yaw" pos="0 0 -0.2">
            <joint name="left-shoulder-yaw" axis="0 0 1" range="-1.7 1.7" armature="0.067" damping="1"/>
            <inertial pos="0 0 -0.04" mass="1" diaginertia="0.001133 0.001133 0.0006"/>
            <geom type="cylinder" size="0.035 0.04" pos="0 0 -0.04" rgba="0.3 0.3 0.35 1"/>
            <body name="left-elbow" pos="0 0 -0.09">
              <joint name="left-elbow" axis="0 1 0" range="-1.4 1.4" armature="0.173" damping="1"/>
              <inertial pos="0.1 0 0" mass="1" diaginertia="0.0006 0.0051 0.0051"/>
              <geom type="capsule" fromto="0 0 0 0.24 0 0" size="0.03" rgba="0.2 0.4 0.7 1"/>
            </body>
          </body>
        </body>
      </body>
      <body name="right-shoulder-roll" pos="-0.01 -0.2 0.32">
        <joint name="right-shoulder-roll" axis="1 0 0" range="-1.3 1.3" armature="0.173" damping="1"/>
        <inertial pos="0 0 0" mass="0.6" diaginertia="0.00036 0.00036 0.00036"/>
        <geom type="sphere" size="0.045" rgba="0.3 0.3 0.35 1"/>
        <body name="right-shoulder-pitch" pos="0 -0.03 0">
          <joint name="right-shoulder-pitch" axis="0 -1 0" range="-2.5 2.5" armature="0.067" damping="1"/>
          <inertial pos="0 0 -0.1" mass="1.4" diaginertia="0.00714 0.00714 0.00084"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.035" rgba="0.2 0.4 0.7 1"/>
          <body name="right-shoulder-yaw" pos="0 0 -0.2">
            <joint name="right-shoulder-yaw" axis="0 0 1" range="-1.7 1.7" armature="0.067" damping="1"/>
            <inertial pos="0 0 -0.04" mass="1" diaginertia="0.001133 0.001133 0.0006"/>
            <geom type="cylinder" size="0.035 0.04" pos="0 0 -0.04" rgba="0.3 0.3 0.35 1"/>
            <body name="right-elbow" pos="0 0 -0.09">
              <joint name="right-elbow" axis="0 -1 0" range="-1.4 1.4" armature="0.173" damping="1"/>
              <inertial pos="0.1 0 0" mass="1" diaginertia="0.0006 0.0051 0.0051"/>
              <geom type="capsule" fromto="0 0 0 0.24 0 0" size="0.03" rgba="0.2 0.4 0.7 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact><exclude body1="left-toe-roll" body2="right-toe-roll"/></contact>
  <custom>
    <numeric name="specc:pelvis_height" data="1.03"/>
    <numeric name="specc:step_width" data="0.22"/>
    <numeric name="specc:sagittal_reach" data="0.55"/>
    <numeric name="specc:lateral_min" data="0.12"/>
    <numeric name="specc:lateral_max" data="0.42"/>
  </custom>
  <equality>
    <connect name="left-achilles" body1="left-achilles-rod" body2="left-heel-spring" anchor="0 0 -0.4437" solref="0.004 1"/>
    <connect name="left-toe-A-rod" body1="left-toe-A-rod" body2="left-toe-roll" anchor="0 0 -0.326864" solref="0.004 1"/>
    <connect name="left-toe-B-rod" body1="left-toe-B-rod" body2="left-toe-roll" anchor="0 0 -0.326864" solref="0.004 1"/>
    <connect name="right-achilles" body1="right-achilles-rod" body2="right-heel-spring" anchor="0 0 -0.4437" solref="0.004 1"/>
    <connect name="right-toe-A-rod" body1="right-toe-A-rod" body2="right-toe-roll" anchor="0 0 -0.326864" solref="0.004 1"/>
    <connect name="right-toe-B-rod" body1="right-toe-B-rod" body2="right-toe-roll" anchor="0 0 -0.326864" solref="0.004 1"/>
  </equality>
  <actuator>
    <motor name="left-hip-roll" joint="left-hip-roll" gear="80" ctrlrange="-1.4 1.4"/>
    <motor name="left-hip-yaw" joint="left-hip-yaw" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="left-hip-pitch" joint="left-hip-pitch" gear="16" ctrlrange="-12.5 12.5"/>
    <motor name="left-knee" joint="left-knee" gear="16" ctrlrange="-12.5 12.5"/>
    <motor name="left-toe-A" joint="left-toe-A" gear="50" ctrlrange="-0.9 0.9"/>
    <motor name="left-toe-B" joint="left-toe-B" gear="50" ctrlrange="-0.9 0.9"/>
    <motor name="right-hip-roll" joint="right-hip-roll" gear="80" ctrlrange="-1.4 1.4"/>
    <motor name="right-hip-yaw" joint="right-hip-yaw" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="right-hip-pitch" joint="right-hip-pitch" gear="16" ctrlrange="-12.5 12.5"/>
    <motor name="right-knee" joint="right-knee" gear="16" ctrlrange="-12.5 12.5"/>
    <motor name="right-toe-A" joint="right-toe-A" gear="50" ctrlrange="-0.9 0.9"/>
    <motor name="right-toe-B" joint="right-toe-B" gear="50" ctrlrange="-0.9 0.9"/>
    <motor name="left-shoulder-roll" joint="left-shoulder-roll" gear="80" ctrlrange="-1.4 1.4"/>
    <motor name="left-shoulder-pitch" joint="left-shoulder-pitch" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="left-shoulder-yaw" joint="left-shoulder-yaw" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="left-elbow" joint="left-elbow" gear="80" ctrlrange="-1.4 1.4"/>
    <motor name="right-shoulder-roll" joint="right-shoulder-roll" gear="80" ctrlrange="-1.4 1.4"/>
    <motor name="right-shoulder-pitch" joint="right-shoulder-pitch" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="right-shoulder-yaw" joint="right-shoulder-yaw" gear="50" ctrlrange="-1.4 1.4"/>
    <motor name="right-elbow" joint="right-elbow" gear="80" ctrlrange="-1.4 1.4"/>
  </actuator>
  <sensor>
    <framequat name="imu-orientation" objtype="site" objname="imu"/>
    <gyro name="imu-gyro" site="imu"/>
    <accelerometer name="imu-accelerometer" site="imu"/>
    <jointpos name="left-hip-roll-pos" joint="left-hip-roll"/>
    <jointpos name="left-hip-yaw-pos" joint="left-hip-yaw"/>
    <jointpos name="left-hip-pitch-pos" joint="left-hip-pitch"/>
    <jointpos name="left-knee-pos" joint="left-knee"/>
    <jointpos name="left-toe-A-pos" joint="left-toe-A"/>
    <jointpos name="left-toe-B-pos" joint="left-toe-B"/>
    <jointpos name="right-hip-roll-pos" joint="right-hip-roll"/>
    <jointpos name="right-hip-yaw-pos" joint="right-hip-yaw"/>
    <jointpos name="right-hip-pitch-pos" joint="right-hip-pitch"/>
    <jointpos name="right-knee-pos" joint="right-knee"/>
    <jointpos name="right-toe-A-pos" joint="right-toe-A"/>
    <jointpos name="right-toe-B-pos" joint="right-toe-B"/>
  </sensor>
</mujoco>
