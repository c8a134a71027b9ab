# written by tools/recovery_scenarios.py: edit the tool, not this file
name: recovery_fault_can_to_can_plate
kind: recovery
description: '''pick up the can'' is ended by a robot fault 3.4 s into it; then ''put the can on the plate''
  must complete from wherever the arm was left, retracting first and putting down anything it holds. Written
  by tools/recovery_scenarios.py.'
scene:
  seed: 238
  objects:
  - can
  - toy
  - basket
  - plate
max_seconds: 90
timeline:
- at: 0.5
  say: Could you pick up the can?
  label: first
- when: acting
  delay: 3.4
  fault: camera frame lost
  label: fault
- delay: 1.0
  say: Please put the can on the plate.
  label: second
expect:
- type: task_completed
  after: second
  task: put the can on the plate
  end_spoken: true
  within_s: 45
