name: voice_interruption
kind: voice_interruption
description: >
  The robot is giving a long spoken answer; a new question cuts it mid-utterance and the
  Standby model, now Active, answers.
scene: {seed: 21, objects: [can, toy, basket, plate]}
max_seconds: 15
timeline:
  - {at: 0.5, say: "What do you see on the table?", label: first}
  - {when: speaking, delay: 1.2, say: "Is there a plate?", label: interrupt}
expect:
  - {type: answered, after: first, within_s: 1.0}
  - {type: speech_cut, after: interrupt, within_ticks: 3}
  - {type: answered, after: interrupt, within_s: 1.0}
