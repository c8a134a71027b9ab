# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_can_plate_to_toy_basket
kind: recovery
description: '''put the can on the plate'' is e-stopped 3.4 s into it, then reset; then ''put the toy
  in the basket'' must complete from wherever the arm was left, retracting first and putting down anything
  it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 222
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you put the can on the plate?
  label: first
- when: acting
  delay: 3.4
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Please put the toy in the basket.
  label: second
expect:
- type: estop_stopped
  after: estop
  within_ticks: 1
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
