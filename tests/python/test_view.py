"""`uavnav view` and `uavnav scene show --3d` in a real browser: headless
Chromium (WebGL through SwiftShader) opens the page from its file URL, the
page reports what it drew into #report, and we compare that with the run's
`test_episodes.jsonl`, the scene file `uavnav scene save` writes, and the
movers' paths computed here from the scene file's own definitions."""

import json
import math
import shutil
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import uavnav

ROOT = Path(__file__).resolve().parents[2]
PUBLISHED = ROOT / "docs" / "results" / "main-3d"
SETS = ["train.learning_starts=500", "eval.every=1500", "eval.test_episodes=4", "eval.episodes=1"]


def chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    pytest.fail("headless Chromium is needed (scripts/test-python installs Debian's `chromium`)")


def browser(*args: str) -> subprocess.CompletedProcess:
    cmd = [chromium(), "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
           "--window-size=1400,860", "--virtual-time-budget=8000", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


def report(page: Path, hash_: str = "") -> dict:
    res = browser("--dump-dom", f"{page.as_uri()}{hash_}")
    start = res.stdout.index('<pre id="report">') + len('<pre id="report">')
    text = res.stdout[start:res.stdout.index("</pre>", start)]
    assert text, f"the page reported nothing: {res.stderr[-2000:]}"
    return json.loads(text.replace("&quot;", '"').replace("&amp;", "&"))


def dom(page: Path, hash_: str = "") -> str:
    return browser("--dump-dom", f"{page.as_uri()}{hash_}").stdout


def view(uavnav_bin, *args) -> None:
    res = subprocess.run([uavnav_bin, *map(str, args)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr


def scene_file(uavnav_bin, tmp_path, scenario) -> dict:
    view(uavnav_bin, "scene", "save", scenario, "--out", tmp_path / f"{scenario}.json")
    return json.loads((tmp_path / f"{scenario}.json").read_text())["scene"]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    base = tmp_path_factory.mktemp("view")
    uavnav.train(method="sac", scenario="nh-center", steps=1500, seed=3, out=base / "sac", set=SETS)
    return base / "sac"


def episodes(run_dir: Path) -> list[dict]:
    return [json.loads(line) for line in (run_dir / "test_episodes.jsonl").read_text().splitlines()]


def test_the_page_draws_the_chosen_episodes_and_scrubs_to_the_recorded_pose(uavnav_bin, run, tmp_path):
    page = tmp_path / "replay.html"
    view(uavnav_bin, "view", run, "--episodes", "0,2,3", "--out", page)
    recorded = episodes(run)
    obstacles = len(scene_file(uavnav_bin, tmp_path, "nh-center")["obstacles"])
    for ep, step in [(2, 0), (2, 37), (3, recorded[3]["length"]), (0, 10**6)]:
        r = report(page, f"#run=0&episode={ep}&step={step}")
        assert r["webgl"] and r["format"] == 1 and r["runs"] == 1
        (side,) = r["sides"]
        assert (side["trajectories"], side["obstacles"], side["movers"]) == (3, obstacles, 0)
        assert side["episode"] == ep and side["seed"] == 1_000_000 + ep
        k = min(step, recorded[ep]["length"])  # past the end: the last pose
        assert side["step"] == k
        p = side["pose"]
        np.testing.assert_allclose([p["x"], p["y"], p["z"]], recorded[ep]["trajectory"][k], atol=1e-3)
        assert p["yaw"] == pytest.approx(recorded[ep]["steps"]["yaw"][k], abs=1e-4)
    html = dom(page, f"#run=0&episode=2&step=37")
    risks = recorded[2]["steps"]["risks"][37]
    assert f"{risks[0]:.3f}" in html and "band risks" in html and "reward terms, step 37" in html


@pytest.mark.parametrize("mount", ["gimbal", "body"])
def test_a_quadrotor_page_shows_its_attitude_motors_and_camera(uavnav_bin, tmp_path, mount):
    sets = [*SETS, 'env.vehicle="quadrotor"'] + (['env.camera_mount="body"'] if mount == "body" else [])
    run = tmp_path / mount
    uavnav.train(method="sac", scenario="nh-center", steps=1000, seed=2, out=run, set=sets)
    page = tmp_path / "quad.html"
    view(uavnav_bin, "view", run, "--episodes", "1", "--out", page)
    ep = episodes(run)[1]
    s = ep["steps"]
    assert len(s["roll"]) == len(s["pitch"]) == len(s["motors"]) == ep["length"] + 1
    # At the start the vehicle hovers level: every motor at √(m·g / 4k_f) / ω_max.
    frame = tomllib.loads((ROOT / "configs" / "airframes" / "s500.toml").read_text())
    m = frame["motor"]
    hover = math.sqrt(frame["mass"] * 9.81 / (4 * m["k_f"])) / m["omega_max"]
    np.testing.assert_allclose(s["motors"][0], [hover] * 4, atol=1e-3)
    k = max(range(ep["length"] + 1), key=lambda i: abs(s["pitch"][i]) + abs(s["roll"][i]))
    (side,) = report(page, f"#run=0&episode=1&step={k}")["sides"]
    p = side["pose"]
    phi, theta, psi = s["roll"][k], s["pitch"][k], s["yaw"][k]
    assert abs(theta) + abs(phi) > 0.05, "the episode never tilts: nothing to check"
    assert [p["roll"], p["pitch"], p["yaw"]] == pytest.approx([phi, theta, psi], abs=1e-4)
    # The frustum looks along the body's x axis R_z(ψ)·R_y(θ)·R_x(φ)·x when
    # the camera is fixed to the body, else level along the heading.
    body_x = [math.cos(psi) * math.cos(theta), math.sin(psi) * math.cos(theta), -math.sin(theta)]
    level = [math.cos(psi), math.sin(psi), 0.0]
    np.testing.assert_allclose(p["camera"], body_x if mount == "body" else level, atol=1e-4)
    html = dom(page, f"#run=0&episode=1&step={k}")
    assert "attitude and motors at step" in html and "front right" in html
    assert f"{s['motors'][k][0]:.3f}" in html and f"{math.degrees(theta):.1f}°" in html


def test_an_image_page_shows_the_cells_the_policy_saw(uavnav_bin, run, tmp_path):
    """With an image observation the panel draws, at each step, the 12 x 16
    cells the policy saw: the page's levels are the env's observation at
    that step (flying the recorded actions again), 8 bits a cell."""
    from uavnav.envs import UavNavEnv
    image_run = tmp_path / "image"
    uavnav.train(method="sac", scenario="nh-center", steps=1000, seed=2, out=image_run,
                 set=[*SETS, 'env.observation="image"'])
    page = tmp_path / "image.html"
    view(uavnav_bin, "view", image_run, "--episodes", "1", "--out", page)
    ep = episodes(image_run)[1]
    env = UavNavEnv("nh-center", observation="image")
    obs, _ = env.reset(seed=ep["seed"])
    seen = [obs[:192]]
    for a in ep["steps"]["action"]:
        obs, *_ = env.step(np.array(a, np.float32))
        seen.append(obs[:192])
    for k in sorted({0, ep["length"] // 2, ep["length"]}):
        (side,) = report(page, f"#run=0&episode=1&step={k}")["sides"]
        assert side["cells"] == [round(v * 255) for v in seen[k]], f"step {k}"
    html = dom(page, "#run=0&episode=1&step=3")
    assert "what the policy saw: its image, 12 × 16 cells" in html
    # A band run's page has no cells.
    view(uavnav_bin, "view", run, "--episodes", "1", "--out", tmp_path / "bands.html")
    (side,) = report(tmp_path / "bands.html", "#run=0&episode=1&step=0")["sides"]
    assert side["cells"] is None


def test_a_study_page_switches_runs_and_compares_two_on_one_episode(uavnav_bin, tmp_path):
    page = tmp_path / "study.html"
    view(uavnav_bin, "view", PUBLISHED, "--episodes", "0,1", "--out", page)
    methods = ["ddpg", "td3", "sac", "am-sac", "dpca-arf-per-sac"]  # the study's order
    r = report(page, "#run=2&episode=1&step=25&compare=4")
    assert r["runs"] == 5 and [s["run"] for s in r["sides"]] == ["sac seed 0", "dpca-arf-per-sac seed 0"]
    for side, m in zip(r["sides"], ["sac", "dpca-arf-per-sac"]):
        ep = episodes(PUBLISHED / m / "seed0")[1]
        assert side["trajectories"] == 2 and side["episode"] == 1
        np.testing.assert_allclose([side["pose"][a] for a in "xyz"], ep["trajectory"][min(25, ep["length"])], atol=1e-3)
    # These published runs keep trajectories but no per-step log: the page
    # flies their episodes again for it (the same episodes: the poses above).
    html = dom(page, "#run=0&episode=0&step=5")
    assert "band risks" in html and "reward terms, step 5" in html
    assert methods[0] == report(page, "#run=0")["sides"][0]["run"].split()[0]


def shuttle_or_orbit(mover: dict, t: float) -> np.ndarray:
    """A mover's displacement at time t, from docs/scene-format.md's definitions."""
    path, shape = mover["path"], mover["shape"]
    if path["type"] == "shuttle":
        d = np.array(path["displacement"], float)
        u = (path["speed"] * (t + path.get("phase", 0.0)) / np.linalg.norm(d)) % 2.0
        return d * (u if u <= 1 else 2 - u)
    c = np.array(path["center"], float)
    at = np.array(shape["center"][:2], float)
    r0 = at - c
    a = path["speed"] * (t + path.get("phase", 0.0)) / np.linalg.norm(r0)
    r = np.array([math.cos(a) * r0[0] - math.sin(a) * r0[1], math.sin(a) * r0[0] + math.cos(a) * r0[1]])
    return np.append(r - r0, 0.0)


def centre(shape: dict) -> np.ndarray:
    if shape["type"] == "cylinder":
        return np.array([*shape["center"], 0.5 * (shape["z_min"] + shape["z_max"])])
    return np.array(shape["center"], float)


def test_moving_obstacles_are_where_their_paths_put_them(uavnav_bin, tmp_path):
    run = tmp_path / "dyn"
    uavnav.train(method="sac", scenario="nh-center-dynamic", steps=1000, seed=1, out=run,
                 set=["train.learning_starts=500", "eval.every=1000", "eval.test_episodes=2", "eval.episodes=1"])
    page = tmp_path / "dyn.html"
    view(uavnav_bin, "view", run, "--out", page)
    scene = scene_file(uavnav_bin, tmp_path, "nh-center-dynamic")
    first = scene["movers"][0]
    dt = 0.1
    for step in (0, 7):
        (side,) = report(page, f"#run=0&episode=0&step={step}")["sides"]
        assert side["movers"] == len(scene["movers"]) == 20
        want = centre(first["shape"]) + shuttle_or_orbit(first, step * dt)
        np.testing.assert_allclose(side["first_mover"], want, atol=2e-3)


def test_a_scene_without_a_run(uavnav_bin, tmp_path):
    page = tmp_path / "map.html"
    view(uavnav_bin, "scene", "show", "simple-avoid", "--3d", page)
    r = report(page)
    assert r["webgl"] and r["sides"] == [] and r["obstacles"] == len(scene_file(uavnav_bin, tmp_path, "simple-avoid")["obstacles"])


def test_the_render_is_not_empty(uavnav_bin, run, tmp_path):
    page, shot = tmp_path / "replay.html", tmp_path / "shot.png"
    view(uavnav_bin, "view", run, "--out", page)
    browser(f"--screenshot={shot}", f"{page.as_uri()}#run=0&episode=1&step=20")
    img = np.asarray(Image.open(shot).convert("RGB"))
    canvas = img[40:800, 20:1050]  # the 3D view, left of the panel, between the bars
    colours = len(np.unique(canvas.reshape(-1, 3), axis=0))
    background = (canvas == canvas[0, 0]).all(axis=2).mean()
    assert colours > 500, f"{colours} colours: nothing rendered"
    assert background < 0.5, f"{background:.0%} of the view is one colour"


def test_the_python_package_writes_the_same_page(uavnav_bin, run, tmp_path):
    view(uavnav_bin, "view", run, "--episodes", "1,3", "--out", tmp_path / "cli.html")
    got = uavnav.view(run, tmp_path / "py.html", episodes=[1, 3])
    assert got["runs"] == 1 and got["episodes"] == 2
    assert (tmp_path / "py.html").read_bytes() == (tmp_path / "cli.html").read_bytes()
    with pytest.raises(ValueError, match="--episodes 9: "):
        uavnav.view(run, tmp_path / "bad.html", episodes=[9])
    assert not (tmp_path / "bad.html").exists()
