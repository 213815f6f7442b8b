import csv

import pytest

from experiments import reproduce
from experiments.reproduce import CSV_COLUMNS, load_specs


def test_every_spec_names_a_shipped_agent_and_a_config():
    from experiments.config import get_experiment
    from experiments.reproduce import ROOT

    specs = load_specs()
    assert {s["table"] for s in specs} >= {"table_6_2", "table_6_3", "table_6_4", "fig_6_4"}
    for spec in specs:
        for row in spec["rows"]:
            assert (ROOT / row["agent"]).is_file(), row["agent"]
            get_experiment(row["algo"], row["experiment"], reproduce._config_file(row))
            assert set(row["paper"]) <= set(spec["metrics"])


@pytest.fixture(scope="module")
def tiny_tables(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    assert reproduce.main(["-n", "3", "--out", str(out)]) == 0
    return out


def test_tiny_reproduce_fills_every_row(tiny_tables):
    for spec in load_specs():
        folder = tiny_tables / spec.get("folder", "tables")
        rows = list(csv.DictReader((folder / f"{spec['table']}.csv").open()))
        assert list(rows[0]) == CSV_COLUMNS
        assert len(rows) == len(spec["rows"]) * len(spec["metrics"])
        for r in rows:
            assert r["ours"] != "" and 0.0 <= float(r["ours"]) <= 1.0
            assert float(r["ci_low"]) <= float(r["ours"]) <= float(r["ci_high"])
            assert r["n_episodes"] == "3"
        total = {}
        for r in rows:
            total[r["row"]] = total.get(r["row"], 0.0) + float(r["ours"])
        assert all(t == pytest.approx(1.0, abs=1e-3) for t in total.values())  # outcomes partition
        md = (folder / f"{spec['table']}.md").read_text()
        assert "make reproduce-table" in md
        for row in spec["rows"]:
            figure = f"{spec['table']}_{row['experiment']}_trajectories.png"
            assert (tiny_tables / "figures" / figure).stat().st_size > 0


def test_reproduce_is_deterministic(tiny_tables, tmp_path):
    assert reproduce.main(["-n", "3", "--out", str(tmp_path), "--tables", "table_6_3"]) == 0
    for suffix in (".csv", ".md"):
        a = (tiny_tables / "tables" / f"table_6_3{suffix}").read_bytes()
        assert a == (tmp_path / "tables" / f"table_6_3{suffix}").read_bytes()


def test_unknown_table_is_an_error(tmp_path, capsys):
    assert reproduce.main(["-n", "1", "--out", str(tmp_path), "--tables", "table_9_9"]) == 2
    assert "table_9_9" in capsys.readouterr().err
