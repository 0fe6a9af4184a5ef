"""The house rules of ../shared/architecture.md, checked: the four stage packages never import each
other or the application floor; all of them may stand on the modelio basement."""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]
STAGES = ("motion", "affordance", "graphs", "sim")
OURS = set(STAGES) | {"skilligent", "modelio"}


def imported_packages(package: str) -> set[str]:
    found = set()
    for path in (ROOT / package).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                found.add(node.module.split(".")[0])
    return found & OURS


@pytest.mark.parametrize("package", STAGES)
def test_stage_packages_import_only_themselves_and_the_basement(package):
    assert imported_packages(package) <= {package, "modelio"}


def test_basement_imports_no_stage():
    assert imported_packages("modelio") <= {"modelio"}
