parameters:
  eye_on_hand: false
  robot_base_frame: base
  tracking_base_frame: kinect
transformation:
  x: 1
  y: 2
  z: 3
  qx: 0
  qy: 0
  qz: 0
  qw: 1
