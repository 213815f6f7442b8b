"""RLlib on a two-node Ray cluster started on this machine as the README's recipe does:
a head and a second node of one CPU each, so that two env runners of one CPU each run
one on each node. Both nodes are stopped at the end whatever the outcome, and no
process of theirs is left. Runs where the ``rllib`` extra is installed
(``make test-rllib``, which CI runs), on Linux (it reads ``/proc``)."""

import contextlib
import json
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

ray = pytest.importorskip("ray")
pytestmark = pytest.mark.skipif(not Path("/proc/self/cmdline").exists(), reason="reads /proc")

RAY = str(Path(sys.executable).with_name("ray"))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def processes_of(temp_dir: str) -> list[int]:
    """Pids whose command line names ``temp_dir``: the cluster's GCS, raylets, monitors."""
    pids = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        with contextlib.suppress(OSError):
            if temp_dir.encode() in cmdline.read_bytes():
                pids.append(int(cmdline.parent.name))
    return pids


@contextlib.contextmanager
def two_node_cluster() -> Iterator[tuple[str, str, dict]]:
    """(address, temp dir, environment of its clients) of a Ray head and a second node on
    loopback, one CPU each.

    Ray turns 127.0.0.1 into this host's own address (``resolve_ip_for_localhost``), so
    the nodes talk through this machine only. A fresh auth token guards the cluster; Ray
    reads it when it is imported, so clients run as processes with ``env``.
    """
    port, temp_dir = _free_port(), tempfile.mkdtemp(prefix="rz")  # short: unix socket paths
    token = {"RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN": secrets.token_hex(16)}
    env = {**os.environ, **token}
    address = f"127.0.0.1:{port}"
    node = ["--node-ip-address=127.0.0.1", "--num-cpus=1", "--disable-usage-stats"]
    try:
        subprocess.run(
            [RAY, "start", "--head", f"--port={port}", f"--temp-dir={temp_dir}",
             "--dashboard-host=127.0.0.1", f"--dashboard-port={_free_port()}", *node],
            env=env, check=True, capture_output=True, timeout=300,
        )  # fmt: skip
        subprocess.run(
            [RAY, "start", f"--address={address}", *node],
            env=env, check=True, capture_output=True, timeout=300,
        )  # fmt: skip
        yield address, temp_dir, env
    finally:
        subprocess.run([RAY, "stop", "--force"], env=env, capture_output=True, timeout=300)
        for pid in processes_of(temp_dir):  # anything `ray stop` missed
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, 9)
        shutil.rmtree(temp_dir, ignore_errors=True)


ALIVE_NODES = """
import json, sys, ray
from ray.util.state import list_nodes
ray.init(address=sys.argv[1], log_to_driver=False)
print(json.dumps(sorted(n.node_id for n in list_nodes() if n.state == "ALIVE")))
"""


def test_env_runners_run_on_both_nodes_and_no_ray_process_is_left(tmp_path):
    train = [sys.executable, "-m", "experiments.rllib_train", "--exp", "nav_circle1_empty",
             "--env-runners", "2", "--envs-per-runner", "2", "--iterations", "1",
             "--train-batch", "256", "--eval-episodes", "1", "-f", str(tmp_path)]  # fmt: skip
    with two_node_cluster() as (address, temp_dir, env):
        assert processes_of(temp_dir)
        subprocess.run([*train, "--address", address], env=env, check=True, timeout=1200)
        nodes = subprocess.run(
            [sys.executable, "-c", ALIVE_NODES, address],
            env=env, check=True, timeout=300, capture_output=True, text=True,
        ).stdout  # fmt: skip
    assert not processes_of(temp_dir)
    alive = json.loads(nodes.strip().splitlines()[-1])
    info = yaml.safe_load((tmp_path / "ppo" / "nav_circle1_empty_1" / "train_info.yml").read_text())
    runners = info["env_runner_nodes"]
    assert len(alive) == 2 and sorted(runners) == alive and sorted(runners.values()) == [1, 1]


def test_the_cluster_is_stopped_when_the_test_fails():
    with (
        pytest.raises(RuntimeError, match="a failing test"),
        two_node_cluster() as (_, temp_dir, _),
    ):
        assert processes_of(temp_dir)
        raise RuntimeError("a failing test")
    assert not processes_of(temp_dir)
