# ROS 2 parameters for KITTI-style data (Velodyne HDL-64E + one colour camera, 1242x375).
/**:
  ros__parameters:
    lidar_topic: /kitti/velo/pointcloud
    odometry_topic: /ground_truth/odom
    map_frame: map
    lidar_frame: velo_link
    camera_namespaces: [/kitti/camera_color_left]
    keep_every_nth_ring: 4
    max_range: 50.0
    voxel_size: 0.065
    rejection_ratio: 2.0
