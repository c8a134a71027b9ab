"""``vita-e data|train|eval ...``: curate data, train and evaluate the two models.

Registered by :mod:`vita_e.cli`. torch is imported only when one of these runs.
Every bad input raises :class:`vita_e.errors.InputError` (one line, exit code 2).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from vita_e.errors import InputError
from vita_e.errors import positive as _positive


def _log(msg: str) -> None:
    print(msg, file=sys.stderr)


def cmd_data_controller(args: argparse.Namespace) -> int:
    from vita_e.policy.curation import build_controller_data

    if not Path(args.demos).is_dir():
        raise InputError(f"--demos {args.demos}: no such directory (record demonstrations "
                         "with `vita-e robot demos`)")
    if args.hidden_from is not None and not Path(args.hidden_from).is_file():
        raise InputError(f"--hidden-from {args.hidden_from}: file not found")
    build_controller_data(args.demos, args.out, scenes=_positive(args.scenes, "--scenes"),
                          examples=_positive(args.examples, "--examples"), seed=args.seed,
                          max_episodes=args.max_episodes, reuse_images=args.reuse_images,
                          hidden_from=args.hidden_from, log=_log)
    return 0


def cmd_train_controller(args: argparse.Namespace) -> int:
    from vita_e.policy.train_controller import TrainConfig, train_controller

    if args.finetune and args.init_from is None and not args.resume:
        raise InputError("--finetune needs --init-from CKPT (the controller to continue)")
    if not (args.lr > 0 and args.lr < 1):
        raise InputError(f"--lr {args.lr}: expected a learning rate in (0, 1)")
    cfg = TrainConfig(vision_steps=_positive(args.vision_steps, "--vision-steps"),
                      steps=_positive(args.steps, "--steps"), seed=args.seed, lr=args.lr,
                      every_family=args.every_family)
    m = train_controller(args.data, args.run, args.out, cfg, resume=args.resume,
                         init_from=args.init_from, finetune=args.finetune, log=_log)
    print(json.dumps(m) if args.json else _summary(m))
    return 0


def cmd_train_expert(args: argparse.Namespace) -> int:
    from vita_e.policy.train_expert import ExpertTrainConfig, train_expert

    cfg = ExpertTrainConfig(steps=_positive(args.steps, "--steps"), seed=args.seed)
    m = train_expert(args.demos, args.controller, args.run, args.out, cfg, resume=args.resume,
                     max_episodes=args.max_episodes, log=_log)
    print(json.dumps(m) if args.json else _summary(m))
    return 0


def _summary(m: dict[str, float]) -> str:
    keys = [k for k in m if k.startswith(("val_", "train_seconds", "parameters", "loss"))]
    return "\n".join(f"{k}: {m[k]:.4g}" if isinstance(m[k], float) else f"{k}: {m[k]}"
                     for k in keys)


def cmd_eval_controller(args: argparse.Namespace) -> int:
    from vita_e.policy.evaluate import evaluate_controller, format_controller_table

    result = evaluate_controller(args.utterances, checkpoint=args.checkpoint, seed=args.seed,
                                 show_errors=args.errors, progress=not args.quiet, slips=args.slips)
    if not args.json:
        result.pop("per_item")
    print(json.dumps(result) if args.json else format_controller_table(result))
    return 0


def _noise_scale(value: float) -> float:
    if not 0.0 <= value <= 1.0:
        raise InputError(f"--noise-scale: {value} is not in [0, 1]")
    return value


def cmd_eval_expert(args: argparse.Namespace) -> int:
    from vita_e.policy.evaluate import evaluate_expert

    result = evaluate_expert(args.task, _positive(args.trials, "--trials", 10_000),
                             seed=args.seed, controller=args.controller, expert=args.checkpoint,
                             video=args.video,
                             execute=_positive(args.execute, "--execute", 16),
                             noise_scale=_noise_scale(args.noise_scale), scheme=args.scheme)
    if args.json:
        print(json.dumps(result))
    else:
        print(f"task: {result['task']}")
        print(f"trials: {result['trials']} (seeds {args.seed}..{args.seed + result['trials'] - 1})")
        print(f"{'system':<22} success_rate")
        print(f"{'scripted expert':<22} {result['expert_success_rate']:.3f}")
        how = ("chunks as the runtime runs them: a new chunk every 3 ticks, time-aligned, "
               "blended over the last 3" if args.scheme == "runtime" else
               f"{args.execute} of each 16-action chunk executed, then a new inference")
        print(f"{'flow-matching expert':<22} {result['success_rate']:.3f}  ({how})")
    return 0


def cmd_eval_completion(args: argparse.Namespace) -> int:
    from vita_e.policy.eval_completion import evaluate_completion, format_completion_table
    from vita_e.robot.tasks import task_names

    tasks = list(task_names()) if args.task == "all" else [args.task]
    result = evaluate_completion(tasks, _positive(args.trials, "--trials", 10_000), seed=args.seed,
                                 driver=args.driver, controller=args.controller,
                                 expert=args.checkpoint,
                                 confirmations=_positive(args.confirmations, "--confirmations", 100),
                                 progress=not args.quiet)
    if not args.json:
        for r in result["tasks"].values():
            r.pop("per_episode")
    print(json.dumps(result) if args.json else format_completion_table(result))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("data", help="curate model training data")
    dsub = p.add_subparsers(dest="data_command", required=True, parser_class=type(p))
    q = dsub.add_parser("controller", help="controller examples from scenes and demonstrations")
    q.add_argument("--demos", default="data/demos", help="demonstration dataset directory")
    q.add_argument("--out", default="data/controller", help="folder to write the dataset to")
    q.add_argument("--scenes", type=int, default=2500, help="rendered scenes (arm at home)")
    q.add_argument("--examples", type=int, default=60000, help="training examples to generate")
    q.add_argument("--max-episodes", type=int, default=None,
                   help="use at most this many demonstration episodes (default: all)")
    q.add_argument("--seed", type=int, default=0, help="random seed")
    q.add_argument("--reuse-images", action="store_true",
                   help="keep OUT/images.npz, remake only the examples")
    q.add_argument("--hidden-from", default=None, metavar="CKPT",
                   help="controller checkpoint whose vision finds objects the arm hides in "
                        "demo frames; requests for them are oversampled")
    q.set_defaults(func=cmd_data_controller)

    p = sub.add_parser("train", help="train the controller or the action expert")
    tsub = p.add_subparsers(dest="train_command", required=True, parser_class=type(p))
    q = tsub.add_parser("controller", help="train the controller (vision, then decoder)")
    q.add_argument("--data", default="data/controller", help="dataset folder (from `vita-e data controller`)")
    q.add_argument("--run", default="runs/controller", help="checkpoints + metrics.jsonl")
    q.add_argument("--out", default="vita_e/policy/checkpoints/controller.pt", help="checkpoint to write")
    q.add_argument("--vision-steps", type=int, default=5000, help="steps of the vision pre-training stage")
    q.add_argument("--steps", type=int, default=2000, help="decoder steps")
    q.add_argument("--seed", type=int, default=0, help="random seed")
    q.add_argument("--resume", action="store_true", help="continue from RUN/last.pt")
    q.add_argument("--init-from", default=None, metavar="CKPT",
                   help="keep CKPT's vision encoder and task embeddings (frozen, so an expert "
                        "trained on CKPT stays valid) and train the language decoder only")
    q.add_argument("--finetune", action="store_true",
                   help="with --init-from: continue CKPT's decoder instead of a fresh one")
    q.add_argument("--lr", type=float, default=1e-3, help="peak learning rate (warm-up, cosine)")
    q.add_argument("--every-family", action="store_true",
                   help="train on the validation families and scene seeds too (for the shipped "
                        "model; its validation numbers are then not held out)")
    q.add_argument("--json", action="store_true", help="print a JSON summary at the end")
    q.set_defaults(func=cmd_train_controller)
    q = tsub.add_parser("expert", help="train the flow-matching action expert")
    q.add_argument("--demos", nargs="+", default=["data/demos"],
                   help="demonstration dataset(s), e.g. data/demos data/demos_dart")
    q.add_argument("--controller", default=None, help="controller checkpoint (default: shipped)")
    q.add_argument("--run", default="runs/expert", help="folder for logs and intermediate checkpoints")
    q.add_argument("--out", default="vita_e/policy/checkpoints/expert.pt", help="checkpoint to write")
    q.add_argument("--steps", type=int, default=7500, help="training steps")
    q.add_argument("--max-episodes", type=int, default=None,
                   help="use at most this many demonstration episodes (default: all)")
    q.add_argument("--seed", type=int, default=0, help="random seed")
    q.add_argument("--resume", action="store_true", help="continue from the run folder's last checkpoint")
    q.add_argument("--json", action="store_true", help="print a JSON summary at the end")
    q.set_defaults(func=cmd_train_expert)

    p = sub.add_parser("eval", help="evaluate the controller or the action expert")
    esub = p.add_subparsers(dest="eval_command", required=True, parser_class=type(p))
    q = esub.add_parser("controller", help="per-category accuracy with 95 %% intervals: baseline, "
                                           "text-only ablation, fine-tuned")
    q.add_argument("--utterances", default=None, metavar="FILE",
                   help="utterance set (default: the shipped held-out set, spec/utterances/test.yaml)")
    q.add_argument("--checkpoint", default=None, help="controller checkpoint (default: the shipped one)")
    q.add_argument("--seed", type=int, default=0, help="scene seed of items without their own")
    q.add_argument("--errors", action="store_true",
                   help="list the items the fine-tuned model got wrong, on stderr (also with --json)")
    q.add_argument("--json", action="store_true",
                   help="print one JSON object, with every item's outputs and verdicts (per_item)")
    q.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    q.add_argument("--slips", type=int, default=None, metavar="SEED",
                   help="score a copy with a typo or recognition slip in one content word of each "
                        "utterance ('pick up the cam'), made with this seed")
    q.set_defaults(func=cmd_eval_controller)
    q = esub.add_parser("expert", help="closed-loop success in MuJoCo beside the scripted expert")
    q.add_argument("--task", required=True, help="task to evaluate (`vita-e robot tasks` lists them)")
    q.add_argument("--trials", type=int, default=30, help="closed-loop trials, one seed each")
    q.add_argument("--seed", type=int, default=100000, help="first scene seed (not in training)")
    q.add_argument("--controller", default=None, help="controller checkpoint (default: the shipped one)")
    q.add_argument("--checkpoint", default=None, help="expert checkpoint (default: the shipped one)")
    q.add_argument("--video", default=None, help="write the first trial as .gif/.mp4")
    q.add_argument("--execute", type=int, default=12,
                   help="actions executed from each 16-action chunk before the next inference")
    q.add_argument("--scheme", choices=("runtime", "chunks"), default="runtime",
                   help="runtime: execute chunks as the runtime does (default); chunks: "
                        "--execute actions of each chunk, then infer again")
    q.add_argument("--noise-scale", type=float, default=1.0,
                   help="scale of the flow's initial noise (1: sample, 0: from the mean)")
    q.add_argument("--json", action="store_true", help="print a JSON summary at the end")
    q.set_defaults(func=cmd_eval_expert)
    q = esub.add_parser("completion", help="closed loop: does the controller say [END] only once "
                                           "the simulator says the task is done (premature, "
                                           "missed, delay)")
    q.add_argument("--task", default="all", help="task to run, or all (`vita-e robot tasks` lists them)")
    q.add_argument("--trials", type=int, default=30, help="episodes per task, one seed each")
    q.add_argument("--seed", type=int, default=100000, help="first scene seed (not in training)")
    q.add_argument("--driver", choices=("learned", "scripted"), default="learned",
                   help="what moves the arm: the learned expert, chunked as the runtime does, or the "
                        "scripted expert (every episode succeeds)")
    q.add_argument("--confirmations", type=int, default=4,
                   help="consecutive silent [END] checks that end a task (the runtime's "
                        "end_confirmations)")
    q.add_argument("--controller", default=None, help="controller checkpoint (default: the shipped one)")
    q.add_argument("--checkpoint", default=None, help="expert checkpoint (default: the shipped one)")
    q.add_argument("--json", action="store_true", help="print one JSON object, with every episode")
    q.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    q.set_defaults(func=cmd_eval_completion)
    from vita_e.hearing.evaluate import register_eval

    register_eval(esub)
