<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.handeye_workbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>HandEye Workbench</name>
  <summary>Hand-eye and robot-world calibration with 3D views and reports</summary>
  <description>
    <p>
      HandEye Workbench calibrates a camera mounted on a robot (eye-in-hand) or looking at
      a target carried by the robot (eye-to-hand). It solves AX = XB with the closed-form
      and nonlinear methods of F. Dornaika's thesis, checks every sample against the screw
      invariants of its motions, estimates the uncertainty of the result and shows, in 3D
      and in plots, which samples are bad and why.
    </p>
    <p>
      A guided mode suggests the next robot pose, and a headless mode writes a JSON result,
      an HTML report and figures with no display, for a check after every re-calibration.
    </p>
  </description>
  <launchable type="desktop-id">handeye-workbench.desktop</launchable>
  <!-- The project has no website of its own: its URLs are the repository's on GitHub (the id
       io.github.handeye_workbench is its reverse-DNS form), and the screenshots are the PNGs
       of packaging/screenshots/ in that repository, served raw from its main branch. -->
  <url type="homepage">https://github.com/handeye-workbench/handeye-workbench</url>
  <url type="bugtracker">https://github.com/handeye-workbench/handeye-workbench/issues</url>
  <url type="vcs-browser">https://github.com/handeye-workbench/handeye-workbench</url>
  <provides>
    <binary>handeye-workbench</binary>
    <mediatype>application/x-handeye-workbench-session</mediatype>
  </provides>
  <screenshots>
    <screenshot type="default">
      <caption>A real eye-in-hand data set solved: the 3D scene, the samples, the solvers and the residual plots</caption>
      <image type="source" width="1920" height="1080">https://raw.githubusercontent.com/handeye-workbench/handeye-workbench/main/packaging/screenshots/solved-session.png</image>
    </screenshot>
    <screenshot>
      <caption>Guided mode: the next robot pose, what the samples constrain, two outliers excluded and named</caption>
      <image type="source" width="1920" height="1080">https://raw.githubusercontent.com/handeye-workbench/handeye-workbench/main/packaging/screenshots/guided-mode.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2026-12-15"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
