# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_retraction_can_plate_to_toy
kind: recovery
description: '''put the can on the plate'' is switched to ''pick up the can'' 4.6 s into it, and during
  that retraction switched again; then ''pick up the toy'' must complete from wherever the arm was left,
  retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 235
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Please put the can on the plate.
  label: first
- when: acting
  delay: 4.6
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
