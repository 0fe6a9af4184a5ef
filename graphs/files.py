"""Motivation graph files: GraphML and YAML (read and written), DOT via pydot, PNG if graphviz is
installed. A file written by hand (one of the paper's abnormal graph types, say) loads and is used
as it is; loading validates counts and weights and names the file and the element."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import networkx as nx

from modelio import Fields, ModelFileError, atomic_write_text, read_fields, write_mapping

FORMAT = "skilligent.motivation-graph/1"


def _check(G: nx.DiGraph, path: str) -> nx.DiGraph:
    for u, v, d in G.edges(data=True):
        for key in ("count", "weight"):
            if key in d:
                try:
                    d[key] = float(d[key]) if key == "weight" else int(d[key])
                except (TypeError, ValueError):
                    raise ModelFileError(f"{key} must be a number, got {d[key]!r}", path, f"edge {u}->{v}.{key}") from None
        if "weight" in d and not 0.0 <= d["weight"] <= 1.0:
            raise ModelFileError(f"weight must be in [0, 1], got {d['weight']}", path, f"edge {u}->{v}.weight")
        if "count" in d and d["count"] < 0:
            raise ModelFileError(f"count must not be negative, got {d['count']}", path, f"edge {u}->{v}.count")
    nominal = G.graph.get("nominal", [])
    if isinstance(nominal, str):
        nominal = [n for n in nominal.split(",") if n]
    if not isinstance(nominal, list) or not all(isinstance(n, str) for n in nominal):
        raise ModelFileError(f"nominal must be a list of node names, got {nominal!r}"[:200], path, "nominal")
    missing = [n for n in nominal if n not in G]
    if missing:
        raise ModelFileError(f"nominal sequence names nodes not in the graph: {missing}", path, "nominal")
    G.graph["nominal"] = list(nominal)
    return G


def write_graphml(path: str | os.PathLike, G: nx.DiGraph) -> None:
    H = G.copy()
    H.graph["nominal"] = ",".join(map(str, G.graph.get("nominal", [])))
    H.graph["format"] = FORMAT
    atomic_write_text(path, "\n".join(nx.generate_graphml(H)) + "\n")


def read_graphml(path: str | os.PathLike) -> nx.DiGraph:
    try:
        G = nx.read_graphml(path)
    except Exception as exc:  # networkx raises several kinds for malformed XML
        raise ModelFileError(f"not a readable GraphML file: {exc}", str(path)) from exc
    if not G.is_directed():
        raise ModelFileError("a motivation graph must be directed", str(path))
    return _check(nx.DiGraph(G), str(path))


def write_yaml(path: str | os.PathLike, G: nx.DiGraph) -> None:
    data = {
        "format": FORMAT,
        "nominal": list(G.graph.get("nominal", [])),
        "nodes": [{"id": n, **d} for n, d in G.nodes(data=True)],
        "edges": [{"from": u, "to": v, **d} for u, v, d in G.edges(data=True)],
    }
    write_mapping(path, data)


def read_yaml(path: str | os.PathLike) -> nx.DiGraph:
    top = read_fields(path, FORMAT)
    G = nx.DiGraph()
    for k, node in enumerate(_mappings(top, "nodes")):
        f = Fields(node, str(path), f"nodes[{k}]")
        G.add_node(f.string("id"), **{a: b for a, b in node.items() if a != "id"})
    for k, edge in enumerate(_mappings(top, "edges")):
        f = Fields(edge, str(path), f"edges[{k}]")
        u, v = f.string("from"), f.string("to")
        for end in (u, v):
            if end not in G:
                raise f.error(f"names an unknown node {end!r}", "from" if end == u else "to")
        G.add_edge(u, v, **{a: b for a, b in edge.items() if a not in ("from", "to")})
    G.graph["nominal"] = top.raw("nominal", []) or []
    return _check(G, str(path))


def _mappings(top: Fields, key: str) -> list[dict]:
    """A list of mappings under ``key`` (absent or null: none)."""
    items = top.raw(key, []) or []
    if not isinstance(items, list):
        raise top.error("expected a list", key)
    for k, item in enumerate(items):
        if not isinstance(item, dict):
            raise top.error("expected a mapping", f"{key}[{k}]")
    return items


def to_dot(G: nx.DiGraph) -> str:
    """DOT text via pydot; edges labelled with their weights."""
    H = nx.DiGraph()
    for n, d in G.nodes(data=True):
        H.add_node(str(n), label=f'"{n}\\n{d.get("primitive", "")}"')
    for u, v, d in G.edges(data=True):
        H.add_edge(str(u), str(v), label=f'"{d.get("weight", 1.0):.2f}"')
    return nx.nx_pydot.to_pydot(H).to_string()


def write_png(path: str | os.PathLike, G: nx.DiGraph) -> bool:
    """Render with graphviz's ``dot`` when it is installed; returns whether a PNG was written."""
    if shutil.which("dot") is None:
        return False
    result = subprocess.run(["dot", "-Tpng", "-o", str(path)], input=to_dot(G), text=True, capture_output=True)
    return result.returncode == 0 and Path(path).exists()


def read_graph(path: str | os.PathLike) -> nx.DiGraph:
    """Any motivation graph file: GraphML, the YAML graph over options, or a letter graph
    (:mod:`graphs.letters`, expanded onto its options), told apart by suffix and ``format``."""
    from modelio import read_mapping
    from graphs.letters import FORMAT as LETTERS, letter_graph_from_dict

    if str(path).endswith(".graphml"):
        return read_graphml(path)
    data = read_mapping(path)
    if isinstance(data, dict) and data.get("format") == LETTERS:
        return letter_graph_from_dict(data, str(path))
    return read_yaml(path)
