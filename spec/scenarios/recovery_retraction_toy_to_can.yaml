# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_retraction_toy_to_can
kind: recovery
description: '''pick up the toy'' is switched to ''put the toy in the basket'' 3.4 s into it, and during
  that retraction switched again; then ''pick up the can'' must complete from wherever the arm was left,
  retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 230
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Pick up the toy.
  label: first
- when: acting
  delay: 3.4
  say: Actually, put the toy in the basket instead.
  label: switch
- when: retracting
  delay: 0.3
  say: 'No, wait: pick up the can.'
  label: second
expect:
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
