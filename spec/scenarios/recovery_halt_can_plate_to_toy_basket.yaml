# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_halt_can_plate_to_toy_basket
kind: recovery
description: '''put the can on the plate'' is stopped by voice 3.4 s into it; then ''put the toy in the
  basket'' must complete from wherever the arm was left, retracting first and putting down anything it
  holds. Written by tools/recovery_scenarios.py.'
scene:
  seed: 210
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
- when: acting
  delay: 3.4
  say: Stop.
  label: stop
- delay: 1.2
  say: Could you put the toy in the basket?
  label: second
expect:
- type: halted
  after: stop
  within_ticks: 2
  stopped_within_s: 1.0
- type: task_completed
  after: second
  task: put the toy in the basket
  end_spoken: true
  within_s: 45
