import re
from pathlib import Path


def test_readme_usage_example_runs(tmp_path, monkeypatch):
    text = (Path(__file__).parents[1] / "README.md").read_text()
    code = re.search(r"## Usage\s+```python\n(.*?)```", text, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    assert (tmp_path / "reach.yaml").exists()


def test_readme_affordance_query_example_runs(monkeypatch):
    root = Path(__file__).parents[1]
    text = (root / "README.md").read_text()
    code = re.search(r"labelling a recorded transition:\s+```python\n(.*?)```", text, re.S).group(1)
    monkeypatch.chdir(root)
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["mhat"].shape == scope["ll"].shape == (len(scope["lik"].options),)
    assert len(scope["best"]) == len(scope["models"].affordances)


def test_readme_status_figures_are_those_of_the_results():
    """Every 'N of M' figure in the README's status table is stated in docs/results.md."""
    root = Path(__file__).parents[1]
    status = (root / "README.md").read_text().split("## Status", 1)[1]
    rows = [line for line in status.split("\n## ", 1)[0].splitlines() if line.startswith("|")]
    results = (root / "docs" / "results.md").read_text()
    figures = re.findall(r"\d+(?:-\d+)? of \d+", "\n".join(rows))
    assert figures, "the status table states no figure"
    missing = [f for f in figures if f not in results]
    assert not missing, f"README status figures not in docs/results.md: {missing}"
