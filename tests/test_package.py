"""The project installed as a package (not a checkout) finds its maps, configs and table specs."""

import os
import subprocess
import sys


def test_installed_package_runs_from_another_folder(tmp_path):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    site = tmp_path / "site"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "-q",
         "--target", str(site), root],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert build.returncode == 0, build.stderr[-2000:]
    away = tmp_path / "elsewhere"
    away.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}
    env.pop("SWARM_ZOO_ROOT", None)
    script = (
        "import envs, experiments, zoo_configs;"
        f"assert experiments.__file__.startswith({str(site)!r}), experiments.__file__;"
        "envs.make('multi_robot_navigation_v0', map_name='difficult');"
        "envs.make('swarmzoo/ObstacleAvoidance-v0');"
        "from experiments.config import get_experiment;"
        "get_experiment('ppo', 'nav_circle3_fig6_1'); get_experiment('ddpg', 'oa_ddpg_fixed');"
        "from experiments.reproduce import load_specs; assert len(load_specs()) >= 5;"
        "from experiments.paths import ROOT; import pathlib; assert ROOT == pathlib.Path.cwd()"
    )
    check = subprocess.run([sys.executable, "-c", script], cwd=away, env=env,
                           capture_output=True, text=True, timeout=300)  # fmt: skip
    assert check.returncode == 0, check.stderr[-2000:]
    helped = subprocess.run([sys.executable, "-m", "experiments.reproduce", "--help"], cwd=away,
                            env=env, capture_output=True, text=True, timeout=300)  # fmt: skip
    assert helped.returncode == 0 and "--n-episodes" in helped.stdout
