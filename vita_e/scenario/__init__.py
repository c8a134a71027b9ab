"""Spec-driven scenarios: files, the runner, the judge, the success table and the demo."""

from vita_e.scenario.schema import KINDS, Scenario, load_scenario

__all__ = ["Scenario", "load_scenario", "KINDS"]
