"""Message codecs against rosbags' and rclpy's own serialisers and hand-packed byte layouts."""

import dataclasses
import struct

import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from depth_completion_ros.msgs import (
    OUSTER_POINT_DTYPE,
    OUSTER_POINT_DTYPE_RING16,
    XYZ_DTYPE,
    RclpyTypes,
    RosbagsTypes,
    array_to_cloud,
    array_to_image,
    camera_info_to_camera,
    camera_to_camera_info,
    cloud_to_array,
    cloud_xyz,
    image_to_array,
    make_header,
    matrix_to_odometry,
    matrix_to_pose_stamped,
    ns_to_stamp,
    pose_msg_to_matrix,
    stamp_to_ns,
)
from depth_completion_ros.sensors import PinholeCamera, make_pose

JAZZY = get_typestore(Stores.ROS2_JAZZY)
NOETIC = get_typestore(Stores.ROS1_NOETIC)
RCLPY = RclpyTypes()
FLAVOURS = {"rclpy": RCLPY, "rosbags-jazzy": RosbagsTypes(JAZZY), "rosbags-noetic": RosbagsTypes(NOETIC)}
STAMP_NS = 1_700_000_000_123_456_789


@pytest.fixture(params=list(FLAVOURS), ids=list(FLAVOURS))
def types(request):
    return FLAVOURS[request.param]


def is_ros1(types):
    return isinstance(types, RosbagsTypes) and types.typestore is NOETIC


def through_wire(msg, types):
    """Serialise and deserialise with the flavour's own library (rclpy CDR, rosbags CDR or ROS 1)."""
    if types is RCLPY:
        return deserialize_message(serialize_message(msg), type(msg))
    store, msgtype = types.typestore, msg.__msgtype__
    if is_ros1(types):
        return store.deserialize_ros1(store.serialize_ros1(msg, msgtype), msgtype)
    return store.deserialize_cdr(store.serialize_cdr(msg, msgtype), msgtype)


def random_points(dtype, shape, seed=0):
    rng = np.random.default_rng(seed)
    points = np.zeros(shape, dtype)
    for name in dtype.names:
        field = dtype[name]
        base = field.base
        size = shape + field.shape
        if base.kind == "f":
            points[name] = rng.normal(0, 10, size)
        else:
            info = np.iinfo(base)
            points[name] = rng.integers(info.min, info.max, size, dtype=base.newbyteorder("="), endpoint=True)
    return points


ALL_TYPES = np.dtype({
    "names": ["a", "b", "c", "d", "e", "f", "x", "y", "z", "g"],
    "formats": ["i1", "u1", "i2", "u2", "i4", "u4", "f4", "f4", "f4", "f8"],
    "offsets": [0, 3, 4, 8, 12, 16, 24, 28, 32, 40],
    "itemsize": 56,
})
WITH_COUNT = np.dtype({"names": ["x", "y", "z", "normal"], "formats": ["f4", "f4", "f4", ("f4", (3,))],
                       "offsets": [0, 4, 8, 16], "itemsize": 32})
LAYOUTS = {
    "xyz": XYZ_DTYPE,
    "ouster-ring8": OUSTER_POINT_DTYPE,
    "ouster-ring16": OUSTER_POINT_DTYPE_RING16,
    "all-datatypes-padded": ALL_TYPES,
    "count3": WITH_COUNT,
    "big-endian": ALL_TYPES.newbyteorder(">"),
}


def decoded_names(dtype):
    """Field names as sensor_msgs_py decodes them: a count-n field becomes name_0 .. name_{n-1}."""
    names = []
    for name in dtype.names:
        count = dtype[name].shape
        names += [f"{name}_{i}" for i in range(count[0])] if count else [name]
    return names


@pytest.mark.parametrize("layout", list(LAYOUTS))
@pytest.mark.parametrize("shape", [(7,), (3, 5)], ids=["unorganised", "organised"])
def test_cloud_round_trip(types, layout, shape):
    dtype = LAYOUTS[layout]
    points = random_points(dtype, shape)
    msg = through_wire(array_to_cloud(points, "os_lidar", STAMP_NS, types), types)
    assert (msg.height, msg.width) == ((1, 7) if shape == (7,) else (3, 5))
    assert msg.point_step == dtype.itemsize and msg.row_step == msg.width * dtype.itemsize
    assert bool(msg.is_bigendian) == (layout == "big-endian")
    assert msg.header.frame_id == "os_lidar" and stamp_to_ns(msg.header.stamp) == STAMP_NS
    decoded = cloud_to_array(msg)
    assert decoded.shape == shape and decoded.dtype.itemsize == dtype.itemsize
    assert list(decoded.dtype.names) == decoded_names(dtype)
    assert decoded.dtype.isnative
    for name in dtype.names:
        expected = points[name]
        got = decoded[name] if not dtype[name].shape else np.stack(
            [decoded[f"{name}_{i}"] for i in range(dtype[name].shape[0])], axis=-1)
        np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(cloud_xyz(msg), np.stack([points[n] for n in "xyz"], axis=-1).astype(np.float32))


def test_cloud_ouster_offsets_match_driver():
    offsets = {name: OUSTER_POINT_DTYPE.fields[name][1] for name in OUSTER_POINT_DTYPE.names}
    assert offsets == {"x": 0, "y": 4, "z": 8, "intensity": 16, "t": 20, "reflectivity": 24, "ring": 26,
                       "ambient": 28, "range": 32}
    assert OUSTER_POINT_DTYPE.itemsize == 48 == OUSTER_POINT_DTYPE_RING16.itemsize
    assert OUSTER_POINT_DTYPE["ring"] == np.uint8 and OUSTER_POINT_DTYPE_RING16["ring"] == np.uint16
    msg = array_to_cloud(np.zeros((64, 1024), OUSTER_POINT_DTYPE), "os", 0, RCLPY)
    fields = {(f.name, f.offset, f.datatype, f.count) for f in msg.fields}
    assert ("ring", 26, 2, 1) in fields and ("range", 32, 6, 1) in fields and ("t", 20, 6, 1) in fields


def test_cloud_decode_is_a_view_of_native_data(types):
    points = random_points(OUSTER_POINT_DTYPE, (4, 8))
    msg = array_to_cloud(points, "os", 0, types)
    assert np.shares_memory(cloud_to_array(msg), np.frombuffer(msg.data, np.uint8))


def test_plain_xyz_array_and_is_dense(types):
    xyz = np.arange(12, dtype=float).reshape(4, 3)
    msg = array_to_cloud(xyz, "map", 5, types)
    assert [f.name for f in msg.fields] == ["x", "y", "z"] and all(f.datatype == 7 for f in msg.fields)
    assert msg.is_dense
    np.testing.assert_array_equal(cloud_xyz(msg), xyz.astype(np.float32))
    xyz[1, 2] = np.nan
    assert not array_to_cloud(xyz, "map", 5, types).is_dense


def pack_cloud(order, height, width, row_padding):
    """Hand-packed cloud (x, y, z f32 @0, 4, 8; ring u16 @12; t u32 @16; 4 pad bytes) and its values."""
    point_step, fmt = 24, order + "fffHxxI4x"
    row_step = width * point_step + row_padding
    rows, values = [], []
    for r in range(height):
        row = b""
        for c in range(width):
            v = (0.5 * r - c, c * 1.25, -3.0 + r, r * 10 + c, 1000 * r + c)
            values.append(v)
            row += struct.pack(fmt, *v)
        rows.append(row + b"\xab" * row_padding)
    fields = [("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("ring", 12, 4), ("t", 16, 6)]
    return b"".join(rows), fields, point_step, row_step, values


@pytest.mark.parametrize("order", [">", "<"], ids=["big-endian", "little-endian"])
@pytest.mark.parametrize("height", [1, 3])
def test_hand_packed_cloud_through_rosbags_and_rclpy(order, height):
    width = 4
    data, fields, point_step, row_step, values = pack_cloud(order, height, width, row_padding=5)
    T = JAZZY.types
    msg = T["sensor_msgs/msg/PointCloud2"](
        header=T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=3, nanosec=7), frame_id="os"),
        height=height, width=width,
        fields=[T["sensor_msgs/msg/PointField"](name=n, offset=o, datatype=d, count=1) for n, o, d in fields],
        is_bigendian=order == ">", point_step=point_step, row_step=row_step,
        data=np.frombuffer(data, np.uint8), is_dense=True,
    )
    raw = bytes(JAZZY.serialize_cdr(msg, "sensor_msgs/msg/PointCloud2"))
    from sensor_msgs.msg import PointCloud2

    for parsed in (JAZZY.deserialize_cdr(raw, "sensor_msgs/msg/PointCloud2"), deserialize_message(raw, PointCloud2)):
        points = cloud_to_array(parsed)
        assert points.shape == ((width,) if height == 1 else (height, width))
        flat = points.reshape(-1)
        for i, (x, y, z, ring, t) in enumerate(values):
            assert (flat["x"][i], flat["y"][i], flat["z"][i], flat["ring"][i], flat["t"][i]) == (x, y, z, ring, t)
        assert stamp_to_ns(parsed.header.stamp) == 3_000_000_007


def test_rclpy_messages_hold_numpy_sequences_as_given_and_serialise_them():
    """No copy of a cloud's bytes is made building the message (copies held the interpreter lock
    while fusion waited); rclpy's serialiser still reads them, as rosbags does."""
    points = random_points(OUSTER_POINT_DTYPE_RING16, (2, 6))
    msg = array_to_cloud(points, "os", 9, RCLPY)
    assert np.shares_memory(np.asarray(msg.data), points)
    raw = serialize_message(msg)
    assert bytes(deserialize_message(raw, type(msg)).data) == points.tobytes()
    np.testing.assert_array_equal(cloud_to_array(JAZZY.deserialize_cdr(raw, "sensor_msgs/msg/PointCloud2")), points)


def test_cross_library_cloud_and_image():
    """Bytes from rclpy's serialiser read by rosbags, and bytes from rosbags read by rclpy."""
    from sensor_msgs.msg import Image, PointCloud2

    points = random_points(OUSTER_POINT_DTYPE_RING16, (2, 6))
    image = np.arange(20, dtype=np.uint16).reshape(4, 5) * 1000
    rosbags_types = FLAVOURS["rosbags-jazzy"]
    for msg, name, cls in (
        (array_to_cloud(points, "os", 9, RCLPY), "sensor_msgs/msg/PointCloud2", None),
        (array_to_image(image, "mono16", "cam", 9, RCLPY), "sensor_msgs/msg/Image", None),
        (array_to_cloud(points, "os", 9, rosbags_types), "sensor_msgs/msg/PointCloud2", PointCloud2),
        (array_to_image(image, "mono16", "cam", 9, rosbags_types), "sensor_msgs/msg/Image", Image),
    ):
        if cls is None:
            back = JAZZY.deserialize_cdr(serialize_message(msg), name)
        else:
            back = deserialize_message(bytes(JAZZY.serialize_cdr(msg, name)), cls)
        if name.endswith("PointCloud2"):
            np.testing.assert_array_equal(cloud_to_array(back), points)
        else:
            np.testing.assert_array_equal(image_to_array(back, "mono16"), image)
        assert stamp_to_ns(back.header.stamp) == 9


def test_cloud_malformed_raises():
    T = JAZZY.types

    def cloud(fields, point_step=16, width=2, row_step=None, data_len=None, height=1):
        row_step = width * point_step if row_step is None else row_step
        n = row_step * height if data_len is None else data_len
        return T["sensor_msgs/msg/PointCloud2"](
            header=make_header("f", 0, FLAVOURS["rosbags-jazzy"]), height=height, width=width,
            fields=[T["sensor_msgs/msg/PointField"](name=a, offset=o, datatype=d, count=c) for a, o, d, c in fields],
            is_bigendian=False, point_step=point_step, row_step=row_step, data=np.zeros(n, np.uint8), is_dense=True)

    xyz = [("x", 0, 7, 1), ("y", 4, 7, 1), ("z", 8, 7, 1)]
    with pytest.raises(ValueError, match="data has 31 bytes but PointCloud2 row_step \\* height is 32"):
        cloud_to_array(cloud(xyz, data_len=31))
    with pytest.raises(ValueError, match="point_step 8 is smaller than the fields: 'z' ends at byte 12"):
        cloud_to_array(cloud(xyz, point_step=8))
    with pytest.raises(ValueError, match="'i' ends at byte 20"):
        cloud_to_array(cloud(xyz + [("i", 16, 7, 1)]))
    with pytest.raises(ValueError, match="'z' has unknown datatype 9"):
        cloud_to_array(cloud(xyz[:2] + [("z", 8, 9, 1)]))
    with pytest.raises(ValueError, match="'x' and 'y' overlap at byte 2"):
        cloud_to_array(cloud([("x", 0, 7, 1), ("y", 2, 7, 1)]))
    with pytest.raises(ValueError, match="'n_2' and 'm' overlap at byte 8"):
        cloud_to_array(cloud([("n", 0, 7, 3), ("m", 8, 2, 1)]))
    with pytest.raises(ValueError, match="count 0"):
        cloud_to_array(cloud([("x", 0, 7, 0)]))
    with pytest.raises(ValueError, match="duplicate"):
        cloud_to_array(cloud([("x", 0, 7, 1), ("x", 4, 7, 1)]))
    with pytest.raises(ValueError, match="row_step 20 is smaller than width \\* point_step = 32"):
        cloud_to_array(cloud(xyz, row_step=20))
    with pytest.raises(ValueError, match=r"no field\(s\) \['z'\]"):
        cloud_xyz(cloud(xyz[:2]))
    types = FLAVOURS["rosbags-jazzy"]
    with pytest.raises(ValueError, match="'i' has dtype int64"):
        array_to_cloud(np.zeros(3, [("x", "f4"), ("i", "i8")]), "f", 0, types)
    with pytest.raises(ValueError, match="mixes big- and little-endian"):
        array_to_cloud(np.zeros(3, [("x", "<f4"), ("y", ">f4")]), "f", 0, types)
    with pytest.raises(ValueError, match="1-D \\(unorganised\\) or 2-D"):
        array_to_cloud(np.zeros((2, 2, 2), XYZ_DTYPE), "f", 0, types)
    with pytest.raises(ValueError, match="\\(\\.\\.\\., 3\\)"):
        array_to_cloud(np.zeros((4, 2)), "f", 0, types)


IMAGE_CASES = {
    "mono8": np.arange(12, dtype=np.uint8).reshape(3, 4),
    "mono16": (np.arange(12, dtype=np.uint16).reshape(3, 4) * 5000),
    "32FC1": np.linspace(-1, 80, 12, dtype=np.float32).reshape(3, 4),
    "rgb8": np.arange(36, dtype=np.uint8).reshape(3, 4, 3),
    "bgr8": np.arange(36, dtype=np.uint8).reshape(3, 4, 3)[..., ::-1],
}


@pytest.mark.parametrize("encoding", list(IMAGE_CASES))
def test_image_round_trip(types, encoding):
    image = IMAGE_CASES[encoding]
    msg = through_wire(array_to_image(image, encoding, "cam", STAMP_NS, types), types)
    assert (msg.height, msg.width, msg.encoding, msg.is_bigendian) == (3, 4, encoding, 0)
    assert msg.step == image[0].nbytes
    assert msg.header.frame_id == "cam" and stamp_to_ns(msg.header.stamp) == STAMP_NS
    decoded = image_to_array(msg, encoding)
    assert decoded.dtype == image.dtype and decoded.dtype.isnative
    np.testing.assert_array_equal(decoded, image)


def rosbags_image(encoding, width, height, step, data, is_bigendian=0):
    T = JAZZY.types
    return T["sensor_msgs/msg/Image"](
        header=make_header("cam", 0, FLAVOURS["rosbags-jazzy"]), height=height, width=width, encoding=encoding,
        is_bigendian=is_bigendian, step=step, data=np.frombuffer(data, np.uint8))


def test_padded_step_image_through_rosbags():
    width, height, pad = 3, 2, 7
    rows = [bytes([10 * r + c for c in range(3 * width)]) + b"\xee" * pad for r in range(height)]
    msg = rosbags_image("rgb8", width, height, 3 * width + pad, b"".join(rows))
    parsed = JAZZY.deserialize_cdr(JAZZY.serialize_cdr(msg, "sensor_msgs/msg/Image"), "sensor_msgs/msg/Image")
    image = image_to_array(parsed, "rgb8")
    expected = np.array([[[10 * r + 3 * c + k for k in range(3)] for c in range(width)] for r in range(height)])
    np.testing.assert_array_equal(image, expected)
    assert not np.any(image == 0xEE)


@pytest.mark.parametrize("encoding, fmt, values", [
    ("mono16", "H", [1, 258, 65535, 4096, 0, 1234]),
    ("32FC1", "f", [0.5, -2.25, 1e-3, 42.0, float("inf"), 7.0]),
])
@pytest.mark.parametrize("order", [">", "<"], ids=["big-endian", "little-endian"])
def test_hand_packed_image_byte_order(encoding, fmt, values, order):
    width, height, pad = 3, 2, 2
    size = struct.calcsize(fmt)
    rows = [struct.pack(order + fmt * width, *values[r * width:(r + 1) * width]) + b"\x01" * pad for r in range(height)]
    msg = rosbags_image(encoding, width, height, width * size + pad, b"".join(rows), is_bigendian=int(order == ">"))
    image = image_to_array(msg, encoding)
    assert image.dtype.isnative
    np.testing.assert_array_equal(image, np.array(values, dtype=image.dtype).reshape(height, width))


def test_big_endian_array_encodes_as_big_endian(types):
    image = IMAGE_CASES["mono16"].astype(">u2")
    msg = through_wire(array_to_image(image, "mono16", "cam", 0, types), types)
    assert msg.is_bigendian == 1
    assert bytes(np.frombuffer(msg.data, np.uint8)[:4]) == struct.pack(">HH", *IMAGE_CASES["mono16"][0, :2])
    np.testing.assert_array_equal(image_to_array(msg), IMAGE_CASES["mono16"])


def test_image_malformed_raises():
    with pytest.raises(ValueError, match="unsupported image encoding 'yuv422'"):
        image_to_array(rosbags_image("yuv422", 2, 2, 4, bytes(8)))
    with pytest.raises(ValueError, match="image encoding is 'mono8', expected 'mono16'"):
        image_to_array(rosbags_image("mono8", 2, 2, 2, bytes(4)), "mono16")
    with pytest.raises(ValueError, match="step 5 is smaller than width \\* bytes per pixel = 6"):
        image_to_array(rosbags_image("rgb8", 2, 2, 5, bytes(10)))
    with pytest.raises(ValueError, match="step 7 is smaller than .* = 8 \\(32FC1\\)"):
        image_to_array(rosbags_image("32FC1", 2, 2, 7, bytes(14)))
    with pytest.raises(ValueError, match="data has 7 bytes but Image step \\* height is 8"):
        image_to_array(rosbags_image("mono16", 2, 2, 4, bytes(7)))
    types = FLAVOURS["rosbags-jazzy"]
    with pytest.raises(ValueError, match="mono16 needs uint16 pixels, got float32"):
        array_to_image(np.zeros((2, 2), np.float32), "mono16", "cam", 0, types)
    with pytest.raises(ValueError, match="rgb8 needs an H x W x 3 array, got shape \\(2, 2\\)"):
        array_to_image(np.zeros((2, 2), np.uint8), "rgb8", "cam", 0, types)
    with pytest.raises(ValueError, match="mono8 needs an H x W array"):
        array_to_image(np.zeros((2, 2, 3), np.uint8), "mono8", "cam", 0, types)
    with pytest.raises(ValueError, match="unsupported image encoding '16UC1'"):
        array_to_image(np.zeros((2, 2), np.uint16), "16UC1", "cam", 0, types)


def realsense():
    K = np.array([[421.5, 0, 424.25], [0, 421.0, 239.75], [0, 0, 1]])
    P = np.array([[420.0, 0, 423.0, -21.0], [0, 420.0, 240.0, 0], [0, 0, 1, 0]])
    return PinholeCamera(848, 480, K, [0.1, -0.05, 0.001, -0.002, 0.01], P, "camera_infra1_optical_frame")


def test_camera_info_round_trip(types):
    camera = realsense()
    msg = through_wire(camera_to_camera_info(camera, STAMP_NS, types), types)
    names = ("D", "K", "R", "P") if is_ros1(types) else ("d", "k", "r", "p")
    D, K, R, P = (np.asarray(getattr(msg, n)) for n in names)
    assert msg.distortion_model == "plumb_bob" and D.size == 5
    np.testing.assert_array_equal(R, np.eye(3).ravel())
    np.testing.assert_array_equal(K, camera.K.ravel())
    np.testing.assert_array_equal(P, camera.P.ravel())
    back = camera_info_to_camera(msg)
    assert (back.width, back.height, back.frame_id) == (848, 480, "camera_infra1_optical_frame")
    np.testing.assert_array_equal(back.K, camera.K)
    np.testing.assert_array_equal(back.D, camera.D)
    np.testing.assert_array_equal(back.P, camera.P)
    assert stamp_to_ns(msg.header.stamp) == STAMP_NS


def test_camera_info_four_coefficients_padded_and_rectified_without_model():
    types = FLAVOURS["rosbags-jazzy"]
    camera = PinholeCamera(64, 48, np.array([[50.0, 0, 32], [0, 50, 24], [0, 0, 1]]), [0.1, 0.2, 0.0, 0.0])
    np.testing.assert_array_equal(camera_to_camera_info(camera, 0, types).d, [0.1, 0.2, 0, 0, 0])
    rectified = types.new("sensor_msgs/msg/CameraInfo", width=64, height=48, k=camera.K.ravel(),
                          p=camera.P.ravel(), header=make_header("cam", 0, types))
    assert rectified.distortion_model == "" and rectified.d.size == 0 and not np.any(rectified.r)
    back = camera_info_to_camera(rectified)
    np.testing.assert_array_equal(back.D, np.zeros(5))
    assert not back.is_distorted


def test_camera_info_malformed_raises():
    types = FLAVOURS["rosbags-jazzy"]
    msg = camera_to_camera_info(realsense(), 0, types)
    with pytest.raises(ValueError, match="distortion model 'equidistant' is not supported"):
        camera_info_to_camera(dataclasses.replace(msg, distortion_model="equidistant"))
    R = Rotation.from_euler("z", 0.1).as_matrix().ravel()
    with pytest.raises(ValueError, match="R is not identity"):
        camera_info_to_camera(dataclasses.replace(msg, r=R))
    camera = PinholeCamera(64, 48, np.eye(3) * [50, 50, 1], np.r_[0.1, 0, 0, 0, 0, 0.3, 0, 0])
    with pytest.raises(ValueError, match="plumb_bob has 5 coefficients, the camera has 8"):
        camera_to_camera_info(camera, 0, types)


def test_pose_round_trips(types):
    T = make_pose(Rotation.from_euler("xyz", [0.3, -1.2, 2.5]), [1.5, -2.0, 30.25])
    odom = through_wire(matrix_to_odometry(T, "map", "os_sensor", STAMP_NS, types), types)
    assert (odom.header.frame_id, odom.child_frame_id) == ("map", "os_sensor")
    assert stamp_to_ns(odom.header.stamp) == STAMP_NS
    np.testing.assert_allclose(pose_msg_to_matrix(odom), T, atol=1e-12)
    np.testing.assert_array_equal(np.asarray(odom.pose.covariance), np.zeros(36))
    q = odom.pose.pose.orientation
    np.testing.assert_allclose(np.abs([q.x, q.y, q.z, q.w]), np.abs(Rotation.from_matrix(T[:3, :3]).as_quat()))
    stamped = through_wire(matrix_to_pose_stamped(T, "map", STAMP_NS, types), types)
    assert stamped.header.frame_id == "map"
    np.testing.assert_allclose(pose_msg_to_matrix(stamped), T, atol=1e-12)
    np.testing.assert_allclose(pose_msg_to_matrix(stamped.pose), T, atol=1e-12)


def test_pose_malformed_raises():
    types = FLAVOURS["rosbags-jazzy"]
    with pytest.raises(ValueError, match="rotation is not orthonormal"):
        matrix_to_odometry(np.diag([2.0, 1, 1, 1]), "map", "base", 0, types)
    zero = types.new("geometry_msgs/msg/PoseStamped")
    with pytest.raises(ValueError, match="quaternion has norm 0"):
        pose_msg_to_matrix(zero)
    with pytest.raises(ValueError, match="carries no geometry_msgs/Pose"):
        pose_msg_to_matrix(make_header("map", 0, types))


def test_stamps_and_headers(types):
    stamp = ns_to_stamp(STAMP_NS, types)
    assert (stamp.sec, stamp.nanosec) == (1_700_000_000, 123_456_789)
    assert stamp_to_ns(stamp) == STAMP_NS
    assert stamp_to_ns(ns_to_stamp(0, types)) == 0
    header = through_wire(make_header("base_link", 999_999_999, types), types)
    assert (header.frame_id, header.stamp.sec, header.stamp.nanosec) == ("base_link", 0, 999_999_999)
    if is_ros1(types):
        assert header.seq == 0


def test_rosbags_types_rejects_unknown_field():
    with pytest.raises(ValueError, match="sensor_msgs/msg/Image has no field 'pixels'"):
        FLAVOURS["rosbags-jazzy"].new("sensor_msgs/msg/Image", pixels=np.zeros(3, np.uint8))


def test_map_voxels_updates_carry_whole_changed_tiles_and_rebuild_the_map(types):
    from depth_completion_ros.msgs.map_voxels import (MapVoxelsAssembler, MapVoxelsDiff, cloud_to_update,
                                                      leaves_to_cloud, split_to_tiles)

    tile = 1.0  # voxels of 0.25 m: four a tile
    # Map 1: a 2 m free cube (larger than a tile: it travels as 8 tile pieces) and two voxels in tile (3, 0, 0).
    c1 = np.array([[1.0, 1.0, 1.0], [3.125, 0.125, 0.125], [3.375, 0.125, 0.125]])
    s1, v1 = np.array([2.0, 0.25, 0.25]), np.array([-5.0, 2.0, -1.0], np.float32)
    pieces = split_to_tiles(c1, s1, v1, tile)
    assert len(pieces[1]) == 10 and set(pieces[1][:2]) == {0.25} and np.all(pieces[1][2:] == 1.0)
    np.testing.assert_array_equal(np.sort(pieces[0][2:], axis=0)[[0, -1]], [[0.5, 0.5, 0.5], [1.5, 1.5, 1.5]])
    # Map 2: one voxel of tile (3, 0, 0) changes; a voxel appears in tile (5, 0, 0); the cube is as it was.
    c2 = np.vstack([c1, [[5.125, 0.125, 0.125]]])
    s2, v2 = np.append(s1, 0.25), np.array([-5.0, 2.0, -2.0, 1.0], np.float32)
    diff = MapVoxelsDiff(tile)
    first = diff.changes(c1, s1, v1)
    assert len(first[1]) == 10  # every tile is new
    second = diff.changes(c2, s2, v2)
    np.testing.assert_array_equal(second[0], [[3.125, 0.125, 0.125], [3.375, 0.125, 0.125], [5.125, 0.125, 0.125]])
    np.testing.assert_array_equal(second[2], [2.0, -2.0, 1.0])  # the unchanged voxel of a changed tile comes too
    assert len(diff.changes(c2, s2, v2)[1]) == 0  # nothing changed
    assert len(diff.changes(c2, s2, v2, everything=True)[1]) == 11
    emptied = diff.changes(c2[:1], s2[:1], v2[:1])  # the voxels are gone (a reset): their tiles become unknown
    np.testing.assert_array_equal(emptied[0], [[3.5, 0.5, 0.5], [5.5, 0.5, 0.5]])
    np.testing.assert_array_equal(emptied[1], [1.0, 1.0])
    np.testing.assert_array_equal(emptied[2], [0.0, 0.0])

    # Through the message; the assembler holds map 2, then the cube alone. Updates no newer than its
    # full map are already in it; one that comes before any full map waits for it.
    update = cloud_to_update(leaves_to_cloud(*second, "map", 20, types, tile=tile))
    np.testing.assert_allclose(update[0], second[0])
    assert update[3] == tile
    assembler = MapVoxelsAssembler()
    assembler.update(*update, 20)
    assembler.full(c1, s1, v1, 10)
    assert assembler.stamp_ns == 20
    assembler.update(*update, 15)
    held = assembler.leaves()
    assert len(held[1]) == 11 and sorted(held[2].tolist()) == sorted([-5.0] * 8 + [2.0, -2.0, 1.0])
    assembler.update(*emptied, tile, 30)
    assert sorted(assembler.leaves()[2].tolist()) == [-5.0] * 8 and assembler.stamp_ns == 30


def test_map_voxels_updates_name_every_changed_tile_as_a_per_tile_comparison_does():
    from depth_completion_ros.msgs.map_voxels import MapVoxelsDiff, tile_keys

    rng = np.random.default_rng(7)
    tile, voxel = 0.8, 0.1  # eight voxels a tile edge
    cells = np.unique(rng.integers(-40, 40, (3000, 3)), axis=0)
    rng.shuffle(cells)  # leaves in no particular order, as another producer might send them
    centres, sizes = (cells + 0.5) * voxel, np.full(len(cells), voxel)
    before = rng.choice(np.array([-2.0, -0.5, 1.5], np.float32), len(cells))
    after = before.copy()
    touched = rng.choice(len(cells), 40, replace=False)
    after[touched] = np.where(after[touched] > 0, -1.0, 2.5).astype(np.float32)
    kept = np.ones(len(cells), bool)
    kept[rng.choice(len(cells), 25, replace=False)] = False  # leaves that became unknown

    def key(c):  # the tile of a point, one at a time
        return tuple(int(np.floor(x / tile)) for x in c)

    np.testing.assert_array_equal(np.unique(tile_keys(centres, tile), return_inverse=True)[1],
                                  np.unique([key(c) for c in centres], axis=0, return_inverse=True)[1].ravel())

    def content(c, s, v):
        tiles = {}
        for centre, size, value in zip(c, s, v):
            tiles.setdefault(key(centre), set()).add((*np.float32(centre), np.float32(size), np.float32(value)))
        return tiles

    old, new = content(centres, sizes, before), content(centres[kept], sizes[kept], after[kept])
    changed = {k for k in new if new[k] != old.get(k)}
    emptied = set(old) - set(new)
    diff = MapVoxelsDiff(tile)
    diff.changes(centres, sizes, before)
    got_c, got_s, got_v = diff.changes(centres[kept], sizes[kept], after[kept])
    unknown = got_v == 0
    assert {key(c) for c in got_c[unknown]} == emptied and np.all(got_s[unknown] == tile)
    assert content(got_c[~unknown], got_s[~unknown], got_v[~unknown]) == {k: new[k] for k in changed}
    assert len(changed) > 0 and len(emptied) > 0


def test_map_voxels_update_malformed_raises(types):
    from depth_completion_ros.msgs.map_voxels import MAP_UPDATE_DTYPE, cloud_to_update, leaves_to_cloud

    with pytest.raises(ValueError, match="lacks field"):
        cloud_to_update(leaves_to_cloud(np.zeros((1, 3)), np.ones(1), np.ones(1), "map", 0, types))
    points = np.zeros(2, MAP_UPDATE_DTYPE)
    points["size"], points["tile"] = 0.25, [1.0, 2.0]
    with pytest.raises(ValueError, match="one positive tile edge"):
        cloud_to_update(array_to_cloud(points, "map", 0, types))
    points["tile"] = 0.125
    with pytest.raises(ValueError, match="larger than its tile"):
        cloud_to_update(array_to_cloud(points, "map", 0, types))


def test_map_voxels_rows_go_out_as_they_lie_and_read_back_as_leaves(types):
    from depth_completion_ros.msgs.map_voxels import cloud_to_leaves, cloud_to_update, records_to_cloud

    rows = np.array([[0.5, -1.25, 2.0, 0.065, -0.4], [1e3, 2e3, -3e3, 4.16, 1.5]], np.float32)
    centres, sizes, log_odds = cloud_to_leaves(records_to_cloud(rows, "map", 0, types))
    np.testing.assert_array_equal(np.column_stack([centres, sizes, log_odds]), rows)
    update = cloud_to_update(records_to_cloud(np.column_stack([rows, [8.32, 8.32]]), "map", 0, types))
    assert update[3] == pytest.approx(8.32) and np.array_equal(update[2], rows[:, 4])
    with pytest.raises(ValueError, match="N x 5"):
        records_to_cloud(rows[:, :4], "map", 0, types)


def _markers_as_messages(centres, sizes, resolution, tree_depth, frame_id, stamp_ns, colour, by_height):
    """The MarkerArray leaves_to_markers serialises, built field by field as rclpy messages (the way it
    was built before it wrote CDR itself)."""
    from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
    from std_msgs.msg import ColorRGBA
    from visualization_msgs.msg import Marker, MarkerArray

    from depth_completion_ros.msgs.markers import height_colours, leaf_depths

    depths = leaf_depths(sizes, resolution, tree_depth)
    rgb = height_colours(centres[:, 2]) if by_height else None
    markers = []
    for depth in range(tree_depth + 1):
        at = np.flatnonzero(depths == depth)
        size = resolution * 2.0 ** (tree_depth - depth)
        marker = Marker(header=make_header(frame_id, stamp_ns, RCLPY), ns="map", id=depth, type=Marker.CUBE_LIST,
                        action=Marker.ADD if len(at) else Marker.DELETE, pose=Pose(orientation=Quaternion(w=1.0)),
                        scale=Vector3(x=size, y=size, z=size),
                        color=ColorRGBA(r=colour[0], g=colour[1], b=colour[2], a=colour[3]))
        marker.points = [Point(x=x, y=y, z=z) for x, y, z in centres[at].tolist()]
        if rgb is not None:
            marker.colors = [ColorRGBA(r=r, g=g, b=b, a=1.0) for r, g, b in rgb[at].tolist()]
        markers.append(marker)
    return MarkerArray(markers=markers)


@pytest.mark.parametrize("leaves, by_height", [(0, True), (1, False), (500, True), (500, False)])
def test_marker_array_cdr_reads_back_as_the_messages_it_stands_for(leaves, by_height):
    """What leaves_to_markers writes, read by rclpy's own deserialiser and by rosbags', is the MarkerArray
    built message by message: every field, cube and colour (float32 colours exactly)."""
    from visualization_msgs.msg import MarkerArray

    from depth_completion_ros.msgs.markers import leaves_to_markers

    rng = np.random.default_rng(leaves)
    res, depth = 0.065, 10
    sizes = res * 2.0 ** rng.integers(0, 4, leaves)
    centres = rng.uniform(-30, 30, (leaves, 3))
    colour = (0.0, 1.0, 0.0, 0.3)
    cdr = leaves_to_markers(centres, sizes, res, depth, "map_é", STAMP_NS, colour, by_height)
    assert isinstance(cdr, bytes)
    built = _markers_as_messages(centres, sizes, res, depth, "map_é", STAMP_NS, colour, by_height)
    expected = deserialize_message(serialize_message(built), MarkerArray)  # its float32 fields rounded as sent
    assert deserialize_message(cdr, MarkerArray) == expected
    theirs = JAZZY.deserialize_cdr(cdr, "visualization_msgs/msg/MarkerArray")
    assert [m.id for m in theirs.markers] == list(range(depth + 1)) and theirs.markers[0].header.frame_id == "map_é"
    points = [np.array([[p.x, p.y, p.z] for p in m.points]).reshape(-1, 3) for m in theirs.markers]
    np.testing.assert_array_equal(np.concatenate(points), np.concatenate(
        [np.array([[p.x, p.y, p.z] for p in m.points]).reshape(-1, 3) for m in expected.markers]))
    assert sum(len(m.colors) for m in theirs.markers) == (leaves if by_height else 0)
