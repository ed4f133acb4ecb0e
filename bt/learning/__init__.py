"""Learning from demonstration: frame inference, conditions, backchaining planner, the learned tree.

    learn_tree(demo_set, disambiguation=True) -> LearnedTask   (learn.py)
    infer_frames(demo_set, FrameOptions())    -> FrameInference (frame_inference.py)
    Planner(actions).plan(goal, states)       -> NodeSpec       (planner.py)

Errors: DemonstrationError (bad or too few demonstrations, from core.demonstrations) and
PlanningError (the demonstrated actions cannot reach the goal).
"""

from bt.learning.frame_inference import FrameInference, FrameOptions, InferredAction, infer_frames, min_samples_for
from bt.learning.learn import GoalGroup, LearnedTask, LearningOptions, attach_disambiguation, learn_tree
from bt.learning.planner import PlanningError

__all__ = [
    "FrameInference",
    "FrameOptions",
    "GoalGroup",
    "InferredAction",
    "LearnedTask",
    "LearningOptions",
    "PlanningError",
    "attach_disambiguation",
    "infer_frames",
    "learn_tree",
    "min_samples_for",
]
