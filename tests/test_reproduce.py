import csv
import dataclasses
import math

import pytest
import yaml

import envs
from experiments import reproduce, table_writers, train_records
from experiments.metrics import lookup
from experiments.paths import ROOT
from experiments.table_spec import check_spec, load_specs, parse_spec
from experiments.table_writers import CSV_COLUMNS, RowResult


def test_every_spec_names_a_shipped_agent_a_config_and_declared_metrics():
    specs = load_specs()
    assert {s.table for s in specs} >= {
        "table_6_2", "table_6_3", "table_6_4", "fig_6_4", "seed004_obstacle_avoidance",
    }  # fmt: skip
    for spec in specs:
        check_spec(spec)
        for row in spec.rows:
            assert (ROOT / row.agent).is_file(), row.agent


SMOKE_STEPS = 300
"""The smoke run's cap on episodes (seed 002's 4500 ticks would take most of its time)."""


@pytest.fixture(scope="module")
def tiny_tables(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    args = ["--n-episodes", "2", "--out", str(out), "-j", "2", "--max-steps", str(SMOKE_STEPS)]
    assert reproduce.main(args) == 0
    return out


def _tiny_episodes(spec, row) -> int:
    """A row's test episodes in the tiny run: 2, or its pooled rows' (pools of pools too)."""
    return sum(_tiny_episodes(spec, spec.row_named(n)) for n in row.pool) if row.pool else 2


def test_tiny_reproduce_fills_every_row_of_every_table(tiny_tables):
    for spec in load_specs():
        folder = tiny_tables / spec.folder
        rows = list(csv.DictReader((folder / f"{spec.table}.csv").open()))
        assert list(rows[0]) == CSV_COLUMNS
        assert len(rows) == len(spec.rows) * len(spec.metrics)
        for spec_row, first in zip(spec.rows, rows[:: len(spec.metrics)], strict=True):
            assert first["row"] == spec_row.row
        for r in rows:
            spec_row = spec.row_named(r["row"])
            metric = lookup(spec_row.experiment_config().env_id, r["metric"])
            assert r["n_episodes"] == str(_tiny_episodes(spec, spec_row))
            if r["ours"] == "":  # only a filtered mean or time may have no value at all
                assert metric.kind != "rate" and metric.outcomes
                continue
            value = float(r["ours"])
            assert math.isfinite(value)
            if metric.kind == "rate":
                assert 0.0 <= value <= 1.0
                assert float(r["ci_low"]) <= value <= float(r["ci_high"])
        md = (folder / f"{spec.table}.md").read_text()
        assert table_writers.COMMANDS[spec.part] in md and "Environment parameters" in md
        for row in spec.rows:
            count = spec.trajectories if row.trajectories is None else row.trajectories
            if count > 0 and not row.pool:
                figure = f"{spec.table}_{row.key}_trajectories.png"
                assert (tiny_tables / "figures" / figure).stat().st_size > 0


def test_outcome_rates_partition_the_robots(tiny_tables):
    for spec in load_specs():
        folder = tiny_tables / spec.folder
        rows = list(csv.DictReader((folder / f"{spec.table}.csv").open()))
        env_id = spec.rows[0].experiment_config().env_id
        outcomes = set(envs.env_class(env_id).outcomes)
        if not outcomes <= set(spec.metrics):
            continue
        total = {}
        for r in rows:
            if r["metric"] in outcomes:
                total[r["row"]] = total.get(r["row"], 0.0) + float(r["ours"])
        assert all(t == pytest.approx(1.0, abs=1e-3) for t in total.values())


def test_reproduce_is_deterministic_in_one_process_or_several(tiny_tables, tmp_path):
    """The tiny tables ran with a process per CPU; again in one process, the same bytes
    (seed003_coverage samples its PPO actions)."""
    tables = ["table_6_3", "seed003_coverage"]
    out = ["--n-episodes", "2", "--out", str(tmp_path), "--tables", *tables, "-j", "1",
           "--max-steps", str(SMOKE_STEPS)]  # fmt: skip
    assert reproduce.main(out) == 0
    for table in tables:
        for suffix in (".csv", ".md"):
            a = (tiny_tables / "tables" / f"{table}{suffix}").read_bytes()
            assert a == (tmp_path / "tables" / f"{table}{suffix}").read_bytes()


def test_rows_of_two_tables_with_one_evaluation_play_it_once_and_write_the_same(
    tiny_tables, tmp_path
):
    """optuna_fig6_1 shares two rows (agent, env, episodes) with table_6_2_beyond: in the
    tiny tables they were played once for both, and the table alone writes the same bytes."""
    specs = {s.table: s for s in load_specs(["optuna_fig6_1", "table_6_2_beyond"])}
    keys = {
        table: {reproduce.evaluation_key(spec, row, 2, SMOKE_STEPS) for row in spec.rows}
        for table, spec in specs.items()
    }
    assert len(keys["optuna_fig6_1"] & keys["table_6_2_beyond"]) == 2
    beyond_rows = [r for r in specs["table_6_2_beyond"].rows if not r.pool]
    assert len(keys["table_6_2_beyond"]) == len(beyond_rows)
    out = ["--n-episodes", "2", "--out", str(tmp_path), "--tables", "optuna_fig6_1", "-j", "1",
           "--max-steps", str(SMOKE_STEPS)]  # fmt: skip
    assert reproduce.main(out) == 0
    for suffix in (".csv", ".md"):
        a = (tiny_tables / "optuna" / f"optuna_fig6_1{suffix}").read_bytes()
        assert a == (tmp_path / "optuna" / f"optuna_fig6_1{suffix}").read_bytes()


def test_the_smoke_cap_ends_every_episode_and_the_tables_say_so(tiny_tables):
    row = load_specs(["seed002_recipe"])[0].rows[0]  # the env's own limit: 4500 ticks
    res = reproduce.evaluate_row(row, ["team_reward"], 2, 2, max_steps=40)
    assert [r["steps"] for e in res.episodes for r in e["robots"].values()] == [40] * 8
    assert res.exp.env_kwargs["max_steps"] == 40
    md = (tiny_tables / "tables" / "seed002_table1.md").read_text()
    assert f"max_steps={SMOKE_STEPS}" in md


def test_a_smoke_cap_below_one_is_refused(tmp_path, capsys):
    with pytest.raises(SystemExit):
        reproduce.main(["--out", str(tmp_path), "--max-steps", "0"])
    assert "--max-steps" in capsys.readouterr().err


def test_unknown_table_is_an_error(tmp_path, capsys):
    assert (
        reproduce.main(["--n-episodes", "1", "--out", str(tmp_path), "--tables", "table_9_9"]) == 2
    )
    assert "table_9_9" in capsys.readouterr().err


def test_the_two_parts_split_the_specs_and_a_table_of_the_other_part_is_refused(tmp_path, capsys):
    paper, beyond = load_specs(part="paper"), load_specs(part="beyond")
    assert {s.table for s in paper} | {s.table for s in beyond} == {s.table for s in load_specs()}
    assert not {s.table for s in paper} & {s.table for s in beyond}
    assert {"seed000_idrl", "table_6_2"} <= {s.table for s in paper}
    assert {"seed000_idrl_beyond", "seed001_memory"} <= {s.table for s in beyond}
    with pytest.raises(ValueError, match="seed001_memory"):
        load_specs(["seed001_memory", "table_6_3"], part="paper")
    with pytest.raises(ValueError, match="part 'extra'"):
        load_specs(part="extra")
    args = ["--n-episodes", "1", "--out", str(tmp_path), "--part", "paper"]
    assert reproduce.main([*args, "--tables", "seed001_memory"]) == 2
    assert "seed001_memory" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())  # nothing written


def test_a_published_table_holds_only_the_papers_rows_and_what_its_claims_need():
    """make reproduce-table's 15 minutes: a row of a paper spec has the paper's value, is
    pooled into a row that has one, or is compared by one of the table's claims."""
    for spec in load_specs(part="paper"):
        needed = {name for row in spec.rows if row.paper for name in row.pool}
        needed |= {c[k] for c in spec.claims for k in ("a", "b") if c.get(k)}
        for row in spec.rows:
            assert row.paper or row.row in needed, f"{spec.table}: {row.row!r} is beyond"


def test_a_pooled_row_summarizes_its_parts_episodes():
    parts = [
        RowResult(None, None, {}, 2, {}, [{"seed": k, "robots": {}} for k in range(2)]),
        RowResult(None, None, {}, 1, {}, [{"seed": 9, "robots": {}}]),
    ]
    spec = next(s for s in load_specs() if any(r.pool for r in s.rows))
    row = next(r for r in spec.rows if r.pool)
    res = reproduce.pooled_row(row, parts, [])
    assert [e["seed"] for e in res.episodes] == [0, 1, 9] and res.n_episodes == 3


def test_a_pooled_row_gives_each_parts_value_their_mean_and_range():
    parts = [RowResult(None, None, {"failure": {"value": v}}, 1, {}, []) for v in (0.1, 0.4, 0.7)]
    res = RowResult(None, None, {}, 3, {}, [], parts)
    spread = table_writers.spread_over_parts(res, "failure")
    assert spread["values"] == [0.1, 0.4, 0.7]
    assert spread["mean"] == pytest.approx(0.4) and (spread["low"], spread["high"]) == (0.1, 0.7)


def _spec_yaml(name: str) -> dict:
    return yaml.safe_load((ROOT / "experiments" / "tables" / f"{name}.yaml").read_text())


def test_a_row_pooling_an_unknown_row_is_refused():
    data = _spec_yaml("seed002_table1")
    data["rows"] = [{**r, "pool": ["no such row"]} if "pool" in r else r for r in data["rows"]]
    with pytest.raises(ValueError, match="no such row"):
        check_spec(parse_spec(data, "seed002_table1"))


def test_a_curve_naming_an_experiment_of_no_row_is_refused():
    data = _spec_yaml("seed004_obstacle_avoidance")
    data["curves"] = [{**data["curves"][0], "rows": ["oa_ddpg_fixed", "oa_ddpg_fixd"]}]
    with pytest.raises(ValueError, match="oa_ddpg_fixd"):
        check_spec(parse_spec(data, "seed004_obstacle_avoidance"))


def test_two_rows_drawing_the_same_trajectory_figure_are_refused():
    data = _spec_yaml("seed003_coverage")
    first = next(r for r in data["rows"] if r.get("trajectories", 1) > 0 and "pool" not in r)
    twin = {**first, "row": "the same agent and map again"}
    data["rows"] = [*data["rows"], twin]
    with pytest.raises(ValueError, match="same trajectory figure"):
        check_spec(parse_spec(data, "seed003_coverage"))


@pytest.mark.parametrize("bad", [0, -3, 2.5, "many"])
def test_a_bad_n_parallel_is_refused_by_name(bad):
    with pytest.raises(ValueError, match="n_parallel"):
        parse_spec({**_spec_yaml("table_6_2"), "n_parallel": bad}, "table_6_2")


@pytest.mark.parametrize(
    ("edit", "named"),
    [
        (lambda d: d.update(colour="red"), "colour"),  # an unknown key of the table
        (lambda d: d["rows"][0].update(agnet="x.zip"), "agnet"),  # a misspelt row key
        (lambda d: d["rows"][0].pop("agent"), "agent"),  # a missing row key
        (lambda d: d["rows"][0].update(n_episodes="many"), "n_episodes"),  # a wrong type
        (lambda d: d.update(metrics="success"), "metrics"),
        (lambda d: d.update(rows=[]), "rows"),
        (lambda d: d.update(part="extra"), "part"),  # neither paper nor beyond
    ],
)
def test_a_malformed_spec_names_the_culprit(edit, named):
    data = _spec_yaml("table_6_2")
    edit(data)
    with pytest.raises(ValueError, match=named) as info:
        parse_spec(data, "table_6_2")
    assert "table_6_2" in str(info.value)


def test_a_spec_file_of_malformed_yaml_is_an_error_naming_the_file(tmp_path, monkeypatch):
    from experiments import table_spec

    (tmp_path / "broken_table.yaml").write_text("table: broken_table\nnotes: 'it''s' fine'\n")
    monkeypatch.setattr(table_spec, "TABLE_DIR", tmp_path)
    with pytest.raises(ValueError, match="broken_table.yaml: malformed YAML"):
        load_specs()


def test_every_shipped_trajectory_figure_is_a_rows_and_every_row_has_its_own():
    """No figure outlives its row (a row moved to another table, or dropped)."""
    expected = {
        f"{spec.table}_{row.key}_trajectories.png"
        for spec in load_specs()
        for row in spec.rows
        if not row.pool and spec.trajectories_of(row) > 0
    }
    shipped = {p.name for p in (ROOT / "results" / "figures").glob("*_trajectories.png")}
    assert shipped == expected, (sorted(shipped - expected), sorted(expected - shipped))


def test_claims_are_checked_and_written_under_the_table():
    (spec,) = load_specs(["seed004_obstacle_avoidance"])
    exp = spec.rows[0].experiment_config()

    def result(name, value):
        summary = {"value": value, "ci_low": value - 0.02, "ci_high": value + 0.02, "std": 0.1}
        row = dataclasses.replace(spec.rows[0], row=name, agent="none")
        return RowResult(row, exp, {"success": summary}, 10, {}, [])

    spec = dataclasses.replace(spec, claims=[
        {"claim": "TD3 beats DDPG", "metric": "success", "a": "td3", "b": "ddpg",
         "holds_if": "a better than b"},
        {"claim": "DDPG reaches 50%", "metric": "success", "a": "ddpg", "holds_if": "a >= 0.5"},
    ])  # fmt: skip
    lines = table_writers._claims(spec, [result("td3", 0.95), result("ddpg", 0.45)])
    text = "\n".join(lines)
    assert "| TD3 beats DDPG | td3 | ddpg |" in text and text.count("| yes |") == 1
    assert "| DDPG reaches 50% | ddpg |" in text and "**no**" in text


def test_the_readme_sections_are_written_from_the_tables(tiny_tables, tmp_path):
    import json

    from experiments import summary

    text = summary.results_section(tiny_tables)
    assert "not yet reproduced" not in text
    beyond_at = text.index(summary.PART_HEADINGS["beyond"])
    for spec in load_specs():
        at = text.index(f"### {spec.title}")
        assert (at > beyond_at) == (spec.part == "beyond"), spec.table
    bench = tmp_path / "bench.json"
    row = {"env": "e()", "agents": 3, "agent_steps_per_s": 10, "raw_agent_steps_per_s": 20,
           "peer": "p", "peer_agent_steps_per_s": 5, "ratio_to_peer": 2.0,
           "ratio_to_peer_range": [1.9, 2.1], "step_split": {"x._scan": 0.5},
           "train": {"ppo": 8, "ppo_zero_cost_env": 10}, "train_share_of_ceiling": 0.8,
           "train_share_of_ceiling_range": [0.7, 0.9]}  # fmt: skip
    row["rllib"] = {
        "experiment": "nav", "envs_per_runner": 20, "sampling": {"sb3": 100, "rllib": 60},
        "sampling_rllib_over_sb3": 0.6, "sampling_rllib_over_sb3_range": [0.5, 0.7],
        "training": {"sb3": 50, "rllib": 40}, "training_rllib_over_sb3": 0.8,
        "rllib_sampling_by_env_runners": {"1": 30, "2": 55}, "rllib_two_runners_over_one": 1.83,
    }  # fmt: skip
    bench.write_text(json.dumps([row]))
    table = summary.bench_section(bench)
    assert "| nav | 20 | 100 | 60 | 0.6 (0.5-0.7) | 50 | 40 | 0.8 | 30, 55 | 1.83 |" in table
    assert "| `e()` | 10 | 20 | p: 5 | 2.0 (1.9-2.1) |" in table and "0.8 x the ceiling" in table
    readme = tmp_path / "README.md"
    readme.write_text("a\n<!-- results:begin -->\nold\n<!-- results:end -->\nb\n")
    assert summary.splice(readme.read_text(), "results", "new\n") == (
        "a\n<!-- results:begin -->\nnew\n<!-- results:end -->\nb\n"
    )
    with pytest.raises(ValueError, match="bench:begin"):
        summary.splice(readme.read_text(), "bench", "x\n")


def test_train_chain_sums_wall_time_and_names_an_unrecorded_parent(tmp_path):
    first, second, third = (tmp_path / n for n in ("a_1", "a_2", "a_3"))
    for d in (first, second, third):
        d.mkdir()
    (first / "train_info.yml").write_text("wall_time_s: 60.0\n")
    (second / "train_info.yml").write_text(f"wall_time_s: 30.0\nresumed_from: {first / 'm.zip'}\n")
    (third / "train_info.yml").write_text(f"wall_time_s: 10.0\nresumed_from: {second / 'm.zip'}\n")
    info = train_records.train_chain(third / "a.zip")
    assert info["total_wall_time_s"] == 100.0 and "unrecorded_parent" not in info
    (first / "train_info.yml").unlink()
    info = train_records.train_chain(third / "a.zip")
    assert info["total_wall_time_s"] == 40.0
    assert info["unrecorded_parent"] == str(first / "m.zip")


def test_a_shipped_agent_keeps_its_earlier_runs_records_when_the_runs_are_gone(tmp_path):
    runs = [tmp_path / "logs" / f"a_{k}" for k in (1, 2, 3)]
    for k, d in enumerate(runs):
        d.mkdir(parents=True)
        parent = f"resumed_from: {runs[k - 1] / 'm.zip'}\n" if k else ""
        (d / "train_info.yml").write_text(f"wall_time_s: {10.0 ** (2 - k)}\n{parent}")
    shipped = tmp_path / "results" / "a_1"
    shipped.mkdir(parents=True)
    (shipped / "train_info.yml").write_text((runs[2] / "train_info.yml").read_text())
    assert train_records.main([str(runs[2]), str(shipped)]) == 0
    for d in runs:
        (d / "train_info.yml").unlink()
    info = train_records.train_chain(shipped / "m.zip")
    assert info["total_wall_time_s"] == 111.0 and "unrecorded_parent" not in info
    copies = yaml.safe_load((shipped / train_records.CHAIN_FILE).read_text())
    assert set(copies) == {str(runs[0] / "m.zip"), str(runs[1] / "m.zip")}


def test_a_shipped_record_wins_over_a_newer_run_at_the_same_path(tmp_path):
    """A fresh logs/ numbers its runs anew, so a resumed_from path may now hold another run."""
    first, second = tmp_path / "logs" / "a_1", tmp_path / "logs" / "a_2"
    for d in (first, second):
        d.mkdir(parents=True)
    (first / "train_info.yml").write_text("wall_time_s: 100.0\n")
    (second / "train_info.yml").write_text(f"wall_time_s: 10.0\nresumed_from: {first / 'm.zip'}\n")
    shipped = tmp_path / "results" / "a_1"
    shipped.mkdir(parents=True)
    (shipped / "train_info.yml").write_text((second / "train_info.yml").read_text())
    assert train_records.main([str(second), str(shipped)]) == 0
    (first / "train_info.yml").write_text("wall_time_s: 4000.0\nseed: 2\n")  # another run
    assert train_records.train_chain(shipped / "m.zip")["total_wall_time_s"] == 110.0


def test_shipping_records_refuses_a_folder_without_a_record(tmp_path, capsys):
    with pytest.raises(SystemExit):
        train_records.main([str(tmp_path), str(tmp_path / "dest")])
    assert "has no train_info.yml" in capsys.readouterr().err


def test_a_pooled_rows_training_lists_every_pooled_agents_own_record():
    spec = next(s for s in load_specs() if any(r.pool for r in s.rows))
    row = next(r for r in spec.rows if not r.pool)
    info = {"n_timesteps": 100, "wall_time_s": 120.0, "torch_threads": 1}
    parts = [
        RowResult(dataclasses.replace(row, agent=f"a{seed}.zip"), None, {}, 1,
                  {**info, "seed": seed}, [])
        for seed in (0, 1, 2)
    ]  # fmt: skip
    inner = RowResult(row, None, {}, 2, parts[0].train_info, [], parts[:2])
    pooled = RowResult(row, None, {}, 3, parts[0].train_info, [], [inner, parts[2]])
    lines = table_writers._training_lines(pooled)
    listed = [line for line in lines if line.startswith("- ")]
    assert [line.split("`")[1] for line in listed] == ["a0.zip", "a1.zip", "a2.zip"]
    assert [line.endswith(f"seed {s}.") for s, line in enumerate(listed)] == [True] * 3
    assert table_writers._training_lines(parts[1]) == [
        table_writers._training_line(parts[1].train_info)
    ]
    # one agent on several test maps: its record once, as for an unpooled row
    maps = [RowResult(row, None, {}, 1, parts[0].train_info, []) for _ in range(3)]
    one_agent = RowResult(row, None, {}, 3, parts[0].train_info, [], maps)
    assert table_writers._training_lines(one_agent) == table_writers._training_lines(maps[0])
