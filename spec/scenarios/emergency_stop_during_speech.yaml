name: emergency_stop_during_speech
kind: emergency_stop
description: A stop while the robot is speaking cuts the speech and latches the halt.
scene: {seed: 71, objects: [can, toy, basket, plate]}
max_seconds: 15
timeline:
  - {at: 0.5, say: "What do you see?", label: question}
  - {when: speaking, delay: 1.0, say: "Stop!", label: stop}
expect:
  - {type: halted, after: stop, within_ticks: 2, stopped_within_s: 1.0}
  - {type: speech_cut, after: stop, within_ticks: 3}
