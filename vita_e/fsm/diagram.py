"""Mermaid and Graphviz DOT diagrams of the machines, drawn from the spec."""

from __future__ import annotations

from vita_e.fsm.spec import Spec


def _edges(spec: Spec) -> list[tuple[str, str, str]]:
    """(source, dest, label) for the per-model machine; ``*`` expanded."""
    states = spec.model_states
    merged: dict[tuple[str, str], list[str]] = {}
    for tr in spec.model_machine.transitions:
        sources = states if "*" in tr.source else tr.source
        label = tr.trigger
        if tr.conditions:
            label += f" [{', '.join(tr.conditions)}]"
        if tr.unless:
            label += f" [not {', '.join(tr.unless)}]"
        for src in sources:
            if src == tr.dest and tr.trigger in ("preempt", "abort", "fail"):
                continue  # self-loops that change nothing clutter the picture
            merged.setdefault((src, tr.dest), [])
            if label not in merged[(src, tr.dest)]:
                merged[(src, tr.dest)].append(label)
    return [(s, d, " / ".join(labels)) for (s, d), labels in merged.items()]


def mermaid(spec: Spec) -> str:
    lines = ["stateDiagram-v2", "    direction LR"]
    by_mode: dict[str, list[str]] = {}
    for st in spec.model_machine.states:
        by_mode.setdefault(st.mode or "other", []).append(st.name)
    for mode, names in by_mode.items():
        lines.append(f"    state {mode.capitalize()} {{")
        lines.extend(f"        {n}" for n in names)
        lines.append("    }")
    lines.append(f"    [*] --> {spec.model_machine.initial}")
    for src, dst, label in _edges(spec):
        lines.append(f"    {src} --> {dst}: {label}")
    lines.append("")
    lines.append("    state Role {")
    lines.append("        [*] --> active: model " + spec.role_machine.initial_active)
    for tr in spec.role_machine.transitions:
        for src in tr.source:
            lines.append(f"        {src} --> {tr.dest}: {tr.trigger}")
    lines.append("    }")
    return "\n".join(lines) + "\n"


def dot(spec: Spec) -> str:
    lines = ["digraph vita_e {", "  rankdir=LR;", '  node [shape=box, style=rounded, fontname="Helvetica"];']
    by_mode: dict[str, list[str]] = {}
    for st in spec.model_machine.states:
        by_mode.setdefault(st.mode or "other", []).append(st.name)
    for i, (mode, names) in enumerate(by_mode.items()):
        lines.append(f'  subgraph cluster_{i} {{ label="{mode.capitalize()}";')
        lines.extend(f'    "{n}";' for n in names)
        lines.append("  }")
    lines.append('  "__start" [shape=point];')
    lines.append(f'  "__start" -> "{spec.model_machine.initial}";')
    for src, dst, label in _edges(spec):
        lines.append(f'  "{src}" -> "{dst}" [label="{label}"];')
    lines.append('  subgraph cluster_role { label="Role";')
    for tr in spec.role_machine.transitions:
        for src in tr.source:
            lines.append(f'    "role_{src}" [label="{src}"]; "role_{src}" -> "role_{tr.dest}" [label="{tr.trigger}"];')
    lines.append("  }")
    lines.append("}")
    return "\n".join(lines) + "\n"
