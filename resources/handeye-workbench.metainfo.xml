<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.handeyeworkbench.HandEyeWorkbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>HandEye Workbench</name>
  <summary>Calibrate a camera on a robot: hand-eye AX = XB and robot-world AX = ZB</summary>
  <description>
    <p>
      A calibration workbench for cameras on robots: guided collection of target images and
      robot poses (live from GenICam and V4L2 cameras and a robot over TCP, or a simulated
      cell), every hand-eye solver side by side (Tsai–Lenz, unit quaternions, nonlinear, from
      projection matrices), per-sample residuals and screw invariants in 3D views and plots,
      an uncertainty for the result, sessions that reload, and a headless report for CI.
    </p>
  </description>
  <launchable type="desktop-id">handeye-workbench.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>handeye-workbench</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-15"/>
  </releases>
</component>
