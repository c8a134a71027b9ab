# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_toy_to_can_plate
kind: recovery
description: '''pick up the toy'' is e-stopped 1.0 s into it, then reset; then ''put the can on the plate''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 220
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you pick up the toy?
  label: first
- when: acting
  delay: 1.0
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Please put the can on the plate.
  label: second
expect:
- type: estop_stopped
  after: estop
  within_ticks: 1
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
