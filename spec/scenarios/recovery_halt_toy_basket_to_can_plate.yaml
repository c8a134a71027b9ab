# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_halt_toy_basket_to_can_plate
kind: recovery
description: '''put the toy in the basket'' is stopped by voice 2.2 s into it; then ''put the can on the
  plate'' must complete from wherever the arm was left, retracting first and putting down anything it
  holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 205
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you put the toy in the basket?
  label: first
- when: acting
  delay: 2.2
  say: Stop.
  label: stop
- delay: 1.2
  say: Please put the can on the plate.
  label: second
expect:
- type: halted
  after: stop
  within_ticks: 2
  stopped_within_s: 1.0
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
