"""`uavnav airsim-server` against hostile and broken clients: a number that
is not finite is refused with an RPC error and never stored or flown; one
call's images and simulated time are bounded, with the limit named and
configurable; a malformed, truncated or oversized message ends its own
connection only, its length header never trusted; and memory stays
bounded over 10 000 hostile requests."""

import math
import socket
import struct
import time

import airsim
import msgpack
import msgpackrpc
import numpy as np
import pytest

from conftest import client, ned, start_server

START = np.array([0.0, 0.0, -5.0])  # nh-center's start, NED


@pytest.fixture
def limited():
    """A server with small limits: 2 images a call, requests of 4 KiB."""
    proc, port = start_server("--max-images", "2", "--max-request-bytes", "4096")
    yield proc, port
    proc.terminate()
    proc.wait(timeout=10)




def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def request(msgid: int, method: str, *params) -> bytes:
    return msgpack.packb([0, msgid, method, list(params)], use_bin_type=True)


def answer(sock: socket.socket, unpacker) -> list:
    """The next response on a raw connection."""
    while True:
        for msg in unpacker:
            return msg
        data = sock.recv(1 << 16)
        assert data, "the server closed a connection it should have kept"
        unpacker.feed(data)


def closed_by_server(sock: socket.socket, timeout: float = 10.0) -> bool:
    sock.settimeout(timeout)
    try:
        while True:
            if not sock.recv(1 << 16):
                return True
    except ConnectionResetError:
        return True
    except socket.timeout:
        return False


def test_numbers_that_are_not_finite_are_refused_and_never_stored(server):
    c = client(server)
    c.enableApiControl(True)
    nan_pose = airsim.Pose(airsim.Vector3r(math.nan, 0.0, -5.0), airsim.Quaternionr())
    with pytest.raises(msgpackrpc.error.RPCError, match=r"argument 0\.position\.x_val = NaN is not allowed"):
        c.simSetVehiclePose(nan_pose, True)
    turned = airsim.Pose(airsim.Vector3r(0.0, 0.0, -5.0), airsim.Quaternionr(0.0, 0.0, math.inf, 1.0))
    with pytest.raises(msgpackrpc.error.RPCError, match="orientation.z_val = inf"):
        c.simSetVehiclePose(turned, True)
    with pytest.raises(msgpackrpc.error.RPCError, match="argument 0 = NaN"):
        c.moveByVelocityAsync(math.nan, 0.0, 0.0, 1.0).get()
    with pytest.raises(msgpackrpc.error.RPCError, match="argument 3 = inf"):
        c.moveByVelocityAsync(1.0, 0.0, 0.0, math.inf).get()
    with pytest.raises(msgpackrpc.error.RPCError, match="not allowed: every number must be finite"):
        c.moveToPositionAsync(10.0, 0.0, -5.0, math.nan).get()
    with pytest.raises(msgpackrpc.error.RPCError, match="yaw_or_rate = NaN"):
        c.moveByVelocityAsync(1.0, 0.0, 0.0, 1.0, yaw_mode=airsim.YawMode(True, math.nan)).get()
    with pytest.raises(msgpackrpc.error.RPCError, match="one call runs at most 3600 s"):
        c.simContinueForTime(1e300)
    # Nothing of it was stored or flown: the vehicle is where it started, at rest.
    state = c.getMultirotorState().kinematics_estimated
    np.testing.assert_allclose(ned(state.position), START, atol=1e-12)
    np.testing.assert_allclose(ned(state.linear_velocity), 0.0, atol=1e-12)
    assert c.ping() is True


def test_one_call_asks_for_a_bounded_number_of_images(server, limited):
    depth = airsim.ImageRequest("0", airsim.ImageType.DepthPlanar, True, False)
    c = client(server)
    with pytest.raises(msgpackrpc.error.RPCError, match=r"10000 images in one call is more than the limit, 16 \(--max-images\)"):
        c.simGetImages([depth] * 10000)
    assert len(c.simGetImages([depth] * 16)) == 16
    _, port = limited
    small = client(port)
    with pytest.raises(msgpackrpc.error.RPCError, match="3 images in one call is more than the limit, 2"):
        small.simGetImages([depth] * 3)
    assert len(small.simGetImages([depth] * 2)) == 2


def test_malformed_truncated_and_oversized_messages_end_their_connection_only(limited):
    proc, port = limited
    keeper = client(port)
    ping = request(1, "ping")
    cases = {
        "not a message": b"\xc1\xc1\xc1\xc1",
        "not msgpack-rpc": msgpack.packb({"hello": 1}),
        # A str that says it has 4 GiB - 1 of bytes, then more than the limit of them.
        "a 4 GiB header": b"\x94\x00\x01\xdb" + struct.pack(">I", 0xFFFFFFFF) + b"x" * 8192,
        # An array that says it has 2^32 - 1 items, then a few.
        "a 4 G-item header": b"\xdd" + struct.pack(">I", 0xFFFFFFFF) + b"\xc0" * 8192,
    }
    for name, data in cases.items():
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(data)
        assert closed_by_server(s), f"{name}: the connection stayed open"
        s.close()
        assert keeper.ping() is True, f"after {name}"
    # Truncated: half a request, then the client goes away.
    s = socket.create_connection(("127.0.0.1", port))
    s.sendall(ping[: len(ping) // 2])
    s.close()
    assert keeper.ping() is True
    log = proc.log
    log.seek(0)
    text = log.read()
    assert "longer than 4096 bytes, the limit (--max-request-bytes)" in text, text
    assert "not a msgpack-RPC message" in text, text


def test_memory_stays_bounded_over_ten_thousand_hostile_requests(limited):
    proc, port = limited
    c = client(port)
    depth = airsim.ImageRequest("0", airsim.ImageType.DepthPlanar, True, False)
    c.simGetImages([depth] * 2)  # the image buffers, once
    before = rss_kib(proc.pid)
    nan_pose = {"position": {"x_val": math.nan, "y_val": 0.0, "z_val": 0.0},
                "orientation": {"w_val": 1.0, "x_val": 0.0, "y_val": 0.0, "z_val": 0.0}}
    flood = [{"camera_name": "0", "image_type": 1, "pixels_as_float": True, "compress": False}] * 60
    hostile = [
        ("simSetVehiclePose", nan_pose, True),
        ("simGetImages", flood),
        ("simContinueForTime", 1e300),
        ("moveByVelocity", math.inf, 0.0, 0.0, 1.0),
    ]
    encoded = [request(i, *h) for i, h in enumerate(hostile)]
    assert all(len(e) < 4096 for e in encoded)
    sent = 0
    for round_ in range(25):
        s = socket.create_connection(("127.0.0.1", port))
        unpacker = msgpack.Unpacker(raw=False)
        for i in range(396):
            s.sendall(encoded[i % len(encoded)])
            kind, _, error, _ = answer(s, unpacker)
            assert kind == 1 and error, f"request {i} was not refused"
            sent += 1
        # Four that end a connection each: oversized, truncated, garbage, a huge header.
        s.sendall(b"\x94\x00\x01\xdb" + struct.pack(">I", 0xFFFFFFFF) + b"x" * 5000)
        assert closed_by_server(s)
        s.close()
        for bad in (encoded[0][:7], b"\xc1", b"\xdd\xff\xff\xff\xff"):
            t = socket.create_connection(("127.0.0.1", port))
            t.sendall(bad)
            t.close()
        sent += 4
    assert sent == 10_000
    time.sleep(0.5)
    grown = (rss_kib(proc.pid) - before) / 1024
    assert grown <= 50, f"the server grew by {grown:.1f} MiB over {sent} hostile requests"
    np.testing.assert_allclose(ned(c.simGetVehiclePose().position), START, atol=1e-12)
    assert c.ping() is True
