# Planner configurations in MoveIt's ompl_planning.yaml layout: a `planner_configs` mapping of
# named configurations, each with a `type` (a registry name) and parameters as OMPL reads them.
# Every parameter, with unit, range and default: docs/parameters.md.
planner_configs:
  AATSIPPkConfigDefault:
    type: geometric::AATSIPP
  AATSIPPkConfigInflated:
    type: geometric::AATSIPP
    inflate: 0.2          # m: keep 0.2 m more from dynamic obstacles than contact (the paper's delta)
  AASIPPkConfigDefault:
    type: geometric::AA-SIPP
  SIPPkConfigDefault:
    type: geometric::SIPP

# MoveIt's per-group sections may stay in the same file; this project reads planner_configs only.
mobile_base:
  default_planner_config: AATSIPPkConfigDefault
  planner_configs:
    - AATSIPPkConfigDefault
    - AATSIPPkConfigInflated
