# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_can_plate_to_can
kind: recovery
description: '''put the can on the plate'' is e-stopped 2.2 s into it, then reset; then ''pick up the
  can'' must complete from wherever the arm was left, retracting first and putting down anything it holds.
  Written by tools/recovery_scenarios.py.'
scene:
  seed: 221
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
  delay: 2.2
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Please pick up the can.
  label: second
expect:
- type: estop_stopped
  after: estop
  within_ticks: 1
- type: task_completed
  after: second
  task: pick up the can
  end_spoken: true
  within_s: 45
