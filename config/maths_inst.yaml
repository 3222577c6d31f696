# Newer College maths institute style rig: OS1-64 and three infra cameras (front, left, right; ~270 degrees).
# `dcr launch THIS_FILE --bag PATH` starts the graph; a node alone reads it with
# `--ros-args --params-file THIS_FILE`. The `/**` section is shared by every node, the others are
# per node; anything left out takes the node's default (see `depth_completion_ros/nodes/*.py`).
/**:
  ros__parameters:
    input: completed              # 360°: raw16 | raw64 | completed (16 beams + completed depth); cameras only: sparse16 | sparse64 | completed_only
    lidar_topic: /os1_cloud_node/points
    odometry_topic: /ground_truth/odom
    map_frame: map
    camera_namespaces: [/camera/infra1, /camera_left/infra1, /camera_right/infra1]
    # T_lidar_cam of each camera above (maps camera-frame points into the lidar frame), row-major.
    # Leave it out to take the extrinsics from calibration_file (`dcr launch --bag` finds a
    # simulated bag's ground_truth/calibration.yaml itself).
    camera_extrinsics: [
      0.0, 0.0, 1.0, 0.06,  -1.0, 0.0, 0.0, 0.0,  0.0, -1.0, 0.0, -0.11,  0.0, 0.0, 0.0, 1.0,
      1.0, 0.0, 0.0, 0.0,  0.0, 0.0, 1.0, 0.06,  0.0, -1.0, 0.0, -0.11,  0.0, 0.0, 0.0, 1.0,
      -1.0, 0.0, 0.0, 0.0,  0.0, 0.0, -1.0, -0.06,  0.0, -1.0, 0.0, -0.11,  0.0, 0.0, 0.0, 1.0]
    keep_every_nth_ring: 4        # 64 -> 16 beams, the paper's sparse lidar
    every_nth_scan: 2             # the 10 Hz lidar integrated at the paper's 5 Hz
    sync_slop: 0.05               # s: an image and a scan match when their stamps differ by less
    max_range: 50.0               # m, only depth within this range is projected and integrated
bag_player:
  ros__parameters:
    pacing: realtime              # or lockstep: wait for the mapper after every integrated scan
    rate: 1.0
lidar_camera_sync:
  ros__parameters:
    sync_queue_size: 10
depth_completion:
  ros__parameters:
    model: default                # bundled network, a checkpoint path, or linear | ipbasic
occupancy_mapper:
  ros__parameters:
    lidar_model: os1-64
    voxel_size: 0.065             # m, the paper's finest resolution
    rejection_ratio: 2.0          # rho: reject completed depth with sigma_p > rho * sigma(d)
    publish_period: 1.0           # s between map publications
rrt_star_planner:
  ros__parameters:
    robot_radius: 0.3
    time_budget: 5.0
