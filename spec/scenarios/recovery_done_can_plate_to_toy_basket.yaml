# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_done_can_plate_to_toy_basket
kind: recovery
description: '''put the can on the plate'' is completed; then ''put the toy in the basket'' must complete
  from wherever the arm was left, retracting first and putting down anything it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 258
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Now put the can on the plate, please.
  label: first
- when: idle
  delay: 1.0
  say: Could you put the toy in the basket?
  label: second
expect:
- type: task_completed
  after: first
  task: put the can on the plate
  end_spoken: true
  within_s: 30
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
