samples:
  - effector_wrt_world: [1,0,0,0.1, 0,1,0,0.2, 0,0,1,0.3, 0,0,0,1]
    object_wrt_sensor: &a [1,0,0,0, 0,1,0,0, 0,0,1,0.5, 0,0,0,1]
  - effector_wrt_world: *a
    object_wrt_sensor: *a
