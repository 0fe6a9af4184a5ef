import networkx as nx
import pytest
import yaml

from graphs import learn_motivation_graph, motivation_values, nominal_sequence
from graphs.files import read_graphml, read_yaml, to_dot, write_graphml, write_yaml
from modelio import ModelFileError

SEQS = [list("abcd"), list("abcd"), list("abd"), list("aabcd")]


def test_learned_counts_weights_and_nominal():
    G = learn_motivation_graph(SEQS, {"a": {"primitive": "approach"}})
    assert G["a"]["b"]["count"] == 4 and G["b"]["c"]["count"] == 3 and G["b"]["d"]["count"] == 1
    assert G["b"]["c"]["weight"] == pytest.approx(0.75)
    assert not G.has_edge("a", "a")  # a repeated id is one visit
    assert G.graph["nominal"] == list("abcd") and G.nodes["a"]["primitive"] == "approach"


def paper_chain(mhat, w_edges, d):
    """The paper's recursion along a chain, literally."""
    w, m = [mhat[0]], [mhat[0] * mhat[0]]
    for i in range(1, len(mhat)):
        w.append(mhat[i] + w_edges[i - 1] * d * w[i - 1])
        m.append(w[i] * mhat[i])
    return m


def test_chain_equals_the_paper_recursion():
    G = nx.DiGraph()
    nx.add_path(G, "abcd")
    weights = [0.9, 0.7, 1.0]
    for (u, v), w in zip(zip("abc", "bcd"), weights):
        G[u][v]["weight"] = w
    mhat = {"a": 0.2, "b": 0.9, "c": 0.5, "d": 0.1}
    m = motivation_values(G, mhat, decay=0.6)
    assert [m[n] for n in "abcd"] == pytest.approx(paper_chain([mhat[n] for n in "abcd"], weights, 0.6))


def test_branches_and_several_predecessors_sum():
    G = nx.DiGraph([("a", "c", {"weight": 0.5}), ("b", "c", {"weight": 1.0}), ("a", "d", {"weight": 0.5})])
    mhat = {"a": 0.8, "b": 0.4, "c": 0.5, "d": 0.5}
    m = motivation_values(G, mhat, decay=0.5)
    w_c = 0.5 + 0.5 * (0.5 * 0.8 + 1.0 * 0.4)
    assert m["c"] == pytest.approx(w_c * 0.5)
    assert m["d"] == pytest.approx((0.5 + 0.5 * 0.5 * 0.8) * 0.5)
    assert m["c"] > m["d"]  # two predecessors motivate more than one


def test_cycles_are_the_fixed_point_of_the_recursion():
    G = nx.DiGraph([("a", "b", {"weight": 1.0}), ("b", "c", {"weight": 1.0}), ("c", "a", {"weight": 1.0})])
    mhat = {"a": 0.3, "b": 0.6, "c": 0.9}
    d = 0.7
    w = dict(mhat)
    for _ in range(500):  # iterate the recursion itself around the loop until it settles
        w = {n: mhat[n] + d * sum(G[p][n]["weight"] * w[p] for p in G.predecessors(n)) for n in G}
    m = motivation_values(G, mhat, decay=d)
    assert all(m[n] == pytest.approx(w[n] * mhat[n], rel=1e-9) for n in G)


def test_zero_action_probability_means_no_motivation():
    G = learn_motivation_graph(SEQS)
    m = motivation_values(G, {"a": 0.9, "b": 0.0, "c": 0.8, "d": 0.1}, decay=0.5)
    assert m["b"] == 0.0 and m["c"] > m["d"]


@pytest.mark.parametrize("kwargs, match", [
    ({"decay": 1.0}, "decay"),
    ({"mhat": {"zzz": 0.5}}, "not in the graph"),
    ({"mhat": {"a": 1.5}}, r"\[0, 1\]"),
])
def test_bad_arguments(kwargs, match):
    G = learn_motivation_graph(SEQS)
    args = {"mhat": {"a": 0.5}, "decay": 0.5, **kwargs}
    with pytest.raises(ValueError, match=match):
        motivation_values(G, **args)


def test_files_round_trip_and_hand_written_graph(tmp_path):
    G = learn_motivation_graph(SEQS, {n: {"primitive": f"p_{n}", "model": f"affordances/{n}.yaml"} for n in "abcd"})
    write_graphml(tmp_path / "g.graphml", G)
    write_yaml(tmp_path / "g.yaml", G)
    for H in (read_graphml(tmp_path / "g.graphml"), read_yaml(tmp_path / "g.yaml")):
        assert set(H.edges) == set(G.edges) and H.graph["nominal"] == G.graph["nominal"]
        assert H["b"]["c"]["weight"] == pytest.approx(0.75) and H.nodes["a"]["primitive"] == "p_a"
    # a hand-written abnormal graph (the paper's type 2: a step skipped) is used as it is
    (tmp_path / "skip.yaml").write_text(yaml.safe_dump({
        "format": "skilligent.motivation-graph/1", "nominal": ["a", "c"],
        "nodes": [{"id": "a"}, {"id": "c"}], "edges": [{"from": "a", "to": "c", "weight": 1.0, "count": 1}]}))
    H = read_yaml(tmp_path / "skip.yaml")
    assert motivation_values(H, {"a": 1.0, "c": 0.5})["c"] == pytest.approx((0.5 + 0.5) * 0.5)
    assert '"a" -> "c"' in to_dot(H) or "a -> c" in to_dot(H)


def test_bad_graph_files_name_file_and_element(tmp_path):
    bad = {"format": "skilligent.motivation-graph/1", "nodes": [{"id": "a"}], "edges": [{"from": "a", "to": "b"}]}
    (tmp_path / "b.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ModelFileError, match=r"edges\[0\].to"):
        read_yaml(tmp_path / "b.yaml")
    bad = {"format": "skilligent.motivation-graph/1", "nodes": [{"id": "a"}, {"id": "b"}],
           "edges": [{"from": "a", "to": "b", "weight": 2.0}]}
    (tmp_path / "w.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ModelFileError, match="a->b.weight"):
        read_yaml(tmp_path / "w.yaml")
    (tmp_path / "x.graphml").write_text("<graphml><oops")
    with pytest.raises(ModelFileError, match="GraphML"):
        read_graphml(tmp_path / "x.graphml")


def test_nominal_of_empty_graph():
    assert nominal_sequence(nx.DiGraph()) == []


def test_compiled_operator_equals_the_function():
    from graphs import MotivationOperator

    G = learn_motivation_graph(SEQS + [list("acbd")])
    op = MotivationOperator(G, decay=0.4)
    p = {"a": 0.1, "b": 0.7, "c": 0.3, "d": 0.9}
    m = op([p[n] for n in op.nodes])
    expected = motivation_values(G, p, decay=0.4)
    assert [expected[n] for n in op.nodes] == pytest.approx(list(m))
    with pytest.raises(ValueError, match="action probabilities"):
        op([0.5])


def test_the_source_variant_feeds_the_active_nodes_successors_alone():
    from graphs import MotivationOperator
    import numpy as np

    G = nx.DiGraph()
    nx.add_path(G, "abc", weight=1.0)
    op = MotivationOperator(G, decay=0.5, active_form="source")
    p = np.array([0.01, 0.4, 0.4])
    plain, active = op(p), op(p, active=op.index["a"])
    assert active[0] == pytest.approx(p[0] ** 2)  # the active node gets nothing from itself
    assert active[1] == pytest.approx((0.4 + 0.5 * 1.0) * 0.4)  # w_b = mhat_b + d w_ab * 1
    assert active[2] == pytest.approx((0.4 + 0.25 * 1.0) * 0.4)  # w_c = mhat_c + d^2 w_ab w_bc
    assert active[1] > plain[1]


def test_the_active_recursion_is_the_papers_recursion_started_at_the_active_node():
    """On a chain a -> b -> c -> d -> e started at b (w_b = 1): w_i = mhat_i + w_(i-1)i d w_(i-1),
    m_i = w_i mhat_i, written out; the nodes before b follow the recursion from a."""
    import numpy as np

    from graphs import MotivationOperator

    rng = np.random.default_rng(3)
    G = nx.DiGraph()
    nodes = list("abcde")
    weights = rng.uniform(0.3, 1.0, 4)
    for (u, v), wt in zip(zip(nodes, nodes[1:]), weights):
        G.add_edge(u, v, weight=float(wt))
    d = 0.5
    op = MotivationOperator(G, decay=d)
    for _ in range(20):
        p = rng.uniform(0, 1, 5)
        w = [p[0], 1.0]
        for i in range(2, 5):
            w.append(p[i] + weights[i - 1] * d * w[i - 1])
        m = op(p, active=op.index["b"])
        assert m == pytest.approx(np.array(w) * p, abs=1e-12)


def test_two_steps_ahead_the_recursion_and_the_source_variant_differ():
    """The recursion carries the motivation of the step between; the source variant does not."""
    import numpy as np

    from graphs import MotivationOperator

    G = nx.DiGraph()
    nx.add_path(G, "abc", weight=1.0)
    p = np.array([0.5, 0.8, 0.4])
    rec = MotivationOperator(G, 0.5)(p, active=0)
    src = MotivationOperator(G, 0.5, active_form="source")(p, active=0)
    assert rec[2] == pytest.approx((0.4 + 0.5 * (0.8 + 0.5)) * 0.4)
    assert src[2] == pytest.approx((0.4 + 0.25) * 0.4)
    assert rec[1] == pytest.approx(src[1]) and rec[0] == pytest.approx(0.5) and src[0] == pytest.approx(0.25)
    with pytest.raises(ValueError, match="active_form"):
        MotivationOperator(G, 0.5, active_form="paper")
