# ROS 2 parameters for the simulated campus (`dcr simulate --rig ncd` / `--rig maths3cam`).
# Loaded with `--ros-args --params-file config/sim_campus.yaml`; every node reads its own section.
/**:
  ros__parameters:
    lidar_topic: /os1_cloud_node/points
    odometry_topic: /ground_truth/odom
    map_frame: map
    lidar_frame: os1_lidar
    camera_namespaces: [/camera/infra1, /camera_left/infra1, /camera_right/infra1]
    keep_every_nth_ring: 4        # 64 -> 16 beams, the paper's sparse lidar
    max_range: 50.0               # m, only depth within this range is integrated
    voxel_size: 0.065             # m, the paper's finest resolution
    rejection_ratio: 2.0          # rho: reject completed depth with sigma_p > rho * sigma(d)
