# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_can_to_toy
kind: recovery
description: '''pick up the can'' is e-stopped 2.2 s into it, then reset; then ''pick up the toy'' must
  complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 213
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Pick up the can.
  label: first
- when: acting
  delay: 2.2
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Now pick up the toy, please.
  label: second
expect:
- type: estop_stopped
  after: estop
  within_ticks: 1
- type: task_completed
  after: second
  task: pick up the toy
  end_spoken: true
  within_s: 45
