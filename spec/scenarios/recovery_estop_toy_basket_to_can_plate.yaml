# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_estop_toy_basket_to_can_plate
kind: recovery
description: '''put the toy in the basket'' is e-stopped 2.2 s into it, then reset; then ''put the can
  on the plate'' must complete from wherever the arm was left, retracting first and putting down anything
  it holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 217
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Please put the toy in the basket.
  label: first
- when: acting
  delay: 2.2
  estop: true
  label: estop
- delay: 1.0
  estop_reset: true
  label: reset
- delay: 0.8
  say: Put the can on the plate.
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
