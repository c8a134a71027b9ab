name: concurrency_question_during_action
kind: concurrency
description: >
  A question while idle, then an action; a question during the action is answered by the
  Standby model while the Active model keeps the arm moving, and the task still completes.
scene: {seed: 11, objects: [can, toy, basket]}
max_seconds: 30
timeline:
  - {at: 0.5, say: "What do you see?", label: idle_question}
  - {when: idle, delay: 0.3, say: "Please pick up the can.", label: act}
  - {when: acting, delay: 1.0, say: "What are you doing right now?", label: question}
expect:
  - {type: answered, after: idle_question, within_s: 1.0}
  - {type: answered_while_acting, after: question, within_s: 1.0, min_progress: 0.95}
  - {type: task_completed, after: act, task: "pick up the can", end_spoken: true, within_s: 25}
