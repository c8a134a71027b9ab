# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_retraction_toy_basket_to_toy
kind: recovery
description: '''put the toy in the basket'' is switched to ''pick up the can'' 1.0 s into it, and during
  that retraction switched again; then ''pick up the toy'' must complete from wherever the arm was left,
  retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 228
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Put the toy in the basket.
  label: first
- when: acting
  delay: 1.0
  say: Actually, pick up the can instead.
  label: switch
- when: retracting
  delay: 0.3
  say: 'No, wait: pick up the toy.'
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
