# ROS 2 parameters for the Newer College Dataset (handheld Ouster OS1-64 + RealSense D435i).
/**:
  ros__parameters:
    lidar_topic: /os1_cloud_node/points
    odometry_topic: /ground_truth/odom
    map_frame: map
    lidar_frame: os1_lidar
    camera_namespaces: [/camera/infra1]
    keep_every_nth_ring: 4
    max_range: 50.0
    voxel_size: 0.065
    rejection_ratio: 2.0
