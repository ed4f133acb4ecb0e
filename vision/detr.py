"""A learned detector: DETR (or any ``transformers`` object-detection checkpoint) on the RGB image.

Why an adapter of our own around the model: the output the rest of vision needs is the same as the
simulator's — a category, a mask and a score per object — so the grasp heuristics and the frame
registry do not care where a detection came from. The adapter

* loads a checkpoint from a local path only (``local_files_only``: nothing is downloaded here), or
  takes a model object (the tests build a tiny randomly initialised one from a config);
* preprocesses as DETR was trained (shortest side ``shortest_edge``, ImageNet mean and std) with
  torch alone, so neither Pillow nor torchvision is needed;
* keeps predictions whose best class (the "no object" class excluded) scores ``threshold`` or
  more, maps the class id to a COCO name (the checkpoint's ``id2label`` when it has real names),
  and converts DETR's normalised (cx, cy, w, h) boxes to pixels;
* takes a segmentation model's masks when it has them (``pred_masks``, e.g. DetrForSegmentation),
  and otherwise cuts the mask out of the box with depth: the pixels that stand above the table
  around the box, largest connected part.

Inference blocks (torch): call :meth:`DetrDetector.detect` from a worker thread.
"""

from __future__ import annotations

from core.errors import BadInputError, missing_dependency
import json
import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from vision.camera import CameraFrame
from vision.coco import COCO_ID2LABEL
from vision.detectors import detection_from_mask
from vision.grasp import GraspSettings, mask_points_in_base
from vision.registry import Detection

log = logging.getLogger(__name__)

DEFAULT_CHECKPOINT = "facebook/detr-resnet-50"
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


class DetectorError(BadInputError, RuntimeError):
    """A detector that cannot be built or run (no checkpoint there, a broken one)."""


def _torch() -> Any:
    try:
        import torch
    except ImportError as exc:
        raise missing_dependency("torch", "the DETR detector") from exc
    return torch


def _transformers() -> Any:
    try:
        import transformers
    except ImportError as exc:
        raise missing_dependency("transformers", "the DETR detector") from exc
    return transformers


def load_detr(checkpoint: str | Path) -> Any:
    """A DETR-style model from a local directory or an already cached hub name, never downloaded."""
    _transformers()
    from transformers import AutoConfig, AutoModelForObjectDetection, DetrForSegmentation
    from transformers.utils import logging as hf_logging

    hf_logging.disable_progress_bar()  # stderr is for the command's one-line reason
    where = str(checkpoint)
    try:
        config = AutoConfig.from_pretrained(where, local_files_only=True)
        if "DetrForSegmentation" in (getattr(config, "architectures", None) or []):
            model = DetrForSegmentation.from_pretrained(where, local_files_only=True)
        else:
            model = AutoModelForObjectDetection.from_pretrained(where, local_files_only=True)
    except (OSError, ValueError, ImportError) as exc:
        raise DetectorError(
            f"cannot load a detector from {where!r}: {str(exc).splitlines()[0]} "
            "(give a local checkpoint directory; nothing is downloaded)"
        ) from exc
    return model.eval()


def _preprocessing(checkpoint: str | Path | None) -> dict[str, Any]:
    """Mean, std and resize settings from a checkpoint's preprocessor_config.json, when it has one."""
    if checkpoint is None:
        return {}
    path = Path(checkpoint) / "preprocessor_config.json"
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise DetectorError(f"{path}: not a readable preprocessor config ({exc})") from exc
    out: dict[str, Any] = {}
    if "image_mean" in data:
        out["mean"] = tuple(data["image_mean"])
    if "image_std" in data:
        out["std"] = tuple(data["image_std"])
    size = data.get("size") or {}
    if isinstance(size, Mapping) and "shortest_edge" in size:
        out["shortest_edge"] = int(size["shortest_edge"])
        if "longest_edge" in size:
            out["longest_edge"] = int(size["longest_edge"])
    return out


def boxes_to_pixels(boxes_cxcywh: NDArray[np.float64], width: int, height: int) -> NDArray[np.float64]:
    """DETR's normalised (cx, cy, w, h) boxes -> (u_min, v_min, u_max, v_max) pixels, clipped to the image."""
    b = np.asarray(boxes_cxcywh, dtype=float).reshape(-1, 4)
    cx, cy, w, h = b[:, 0] * width, b[:, 1] * height, b[:, 2] * width, b[:, 3] * height
    out = np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1)
    out[:, [0, 2]] = out[:, [0, 2]].clip(0, width - 1)
    out[:, [1, 3]] = out[:, [1, 3]].clip(0, height - 1)
    return out


def mask_from_box_and_depth(frame: CameraFrame, box: Sequence[float] | NDArray[np.float64],
                            min_height_m: float = 0.005, border_px: int = 3) -> NDArray[np.bool_]:
    """The pixels of ``box`` that stand above the table, as one connected part.

    The table's height is read off a ring just outside the box (its lower fifth, so an object
    overlapping the ring does not lift it); what rises ``min_height_m`` above it is the object.
    """
    h, w = frame.depth_m.shape
    u0, v0, u1, v1 = (int(round(x)) for x in box)
    u0, v0, u1, v1 = max(u0, 0), max(v0, 0), min(u1, w - 1), min(v1, h - 1)
    mask = np.zeros((h, w), dtype=bool)
    if u1 <= u0 or v1 <= v0:
        return mask
    outer = np.zeros((h, w), dtype=bool)
    outer[max(v0 - border_px, 0):min(v1 + border_px, h - 1) + 1, max(u0 - border_px, 0):min(u1 + border_px, w - 1) + 1] = True
    inner = np.zeros((h, w), dtype=bool)
    inner[v0:v1 + 1, u0:u1 + 1] = True
    ring_points, _ = mask_points_in_base(frame, outer & ~inner)
    box_points, pixels = mask_points_in_base(frame, inner)
    if len(box_points) == 0:
        return mask
    table_z = float(np.percentile(ring_points[:, 2], 20)) if len(ring_points) else float(box_points[:, 2].min())
    above = box_points[:, 2] > table_z + min_height_m
    mask[pixels[above, 0], pixels[above, 1]] = True
    labels, count = ndimage.label(mask)
    if count > 1:
        sizes = ndimage.sum(mask, labels, index=np.arange(1, count + 1))
        mask = labels == (1 + int(np.argmax(sizes)))
    return mask


class DetrDetector:
    """Implements :class:`vision.detectors.Detector` with a ``transformers`` DETR-style model.

    ``model``: a model object, or ``checkpoint`` (a local path) to load one from. ``label_map``
    renames model labels to ours (``{"dining table": None}`` drops one); ``categories`` keeps only
    those. ``id2label`` overrides the model's labels (default: its config's, or COCO's when the
    config has only ``LABEL_k``).
    """

    def __init__(self, checkpoint: str | Path | None = None, *, model: Any = None, threshold: float = 0.7,
                 categories: Sequence[str] | None = None, label_map: Mapping[str, str | None] | None = None,
                 id2label: Mapping[int, str] | None = None, shortest_edge: int = 800, longest_edge: int = 1333,
                 mask_threshold: float = 0.5, min_pixels: int = 30, grasp: GraspSettings | None = None,
                 device: str = "cpu") -> None:
        if not 0.0 <= threshold <= 1.0:
            raise ValueError(f"threshold must be in [0, 1], got {threshold}")
        if model is None:
            model = load_detr(checkpoint if checkpoint is not None else DEFAULT_CHECKPOINT)
        pre = _preprocessing(checkpoint)
        self.model = model.to(device).eval()
        self.device = device
        self.threshold = threshold
        self.categories = set(categories) if categories is not None else None
        self.label_map = dict(label_map or {})
        self.id2label = dict(id2label) if id2label is not None else _labels_of(model)
        self.shortest_edge = int(pre.get("shortest_edge", shortest_edge))
        self.longest_edge = int(pre.get("longest_edge", longest_edge))
        self.mean = tuple(pre.get("mean", IMAGENET_MEAN))
        self.std = tuple(pre.get("std", IMAGENET_STD))
        self.mask_threshold = mask_threshold
        self.min_pixels = min_pixels
        self.grasp = grasp or GraspSettings()

    # -- model ------------------------------------------------------------------------------------

    def _input(self, rgb: NDArray[np.uint8]) -> Any:
        torch = _torch()
        h, w = rgb.shape[:2]
        scale = self.shortest_edge / min(h, w)
        if max(h, w) * scale > self.longest_edge:
            scale = self.longest_edge / max(h, w)
        size = (max(int(round(h * scale)), 1), max(int(round(w * scale)), 1))
        x = torch.from_numpy(np.ascontiguousarray(rgb)).permute(2, 0, 1).float().div(255.0).unsqueeze(0)
        x = torch.nn.functional.interpolate(x, size=size, mode="bilinear", align_corners=False)
        mean = torch.tensor(self.mean).view(1, 3, 1, 1)
        std = torch.tensor(self.std).view(1, 3, 1, 1)
        return ((x - mean) / std).to(self.device)

    def predict(self, rgb: NDArray[np.uint8]) -> list[tuple[str, float, NDArray[np.float64], NDArray[np.bool_] | None]]:
        """(category, score, box in pixels, mask or None) of every prediction over the threshold."""
        torch = _torch()
        h, w = rgb.shape[:2]
        pixel_values = self._input(rgb)
        pixel_mask = torch.ones((1, pixel_values.shape[2], pixel_values.shape[3]), dtype=torch.long, device=self.device)
        with torch.inference_mode():
            out = self.model(pixel_values=pixel_values, pixel_mask=pixel_mask)
        probs = out.logits[0].softmax(-1)[:, :-1]  # the last class is "no object"
        scores, labels = probs.max(-1)
        keep = (scores >= self.threshold).nonzero().flatten().tolist()
        boxes = boxes_to_pixels(out.pred_boxes[0].float().cpu().numpy(), w, h)
        masks = getattr(out, "pred_masks", None)
        results = []
        for q in keep:
            category = self._category(int(labels[q]))
            if category is None:
                continue
            mask = None
            if masks is not None:
                m = torch.nn.functional.interpolate(masks[:, q:q + 1].float(), size=(h, w), mode="bilinear",
                                                    align_corners=False)
                mask = (m[0, 0].sigmoid() > self.mask_threshold).cpu().numpy()
            results.append((category, float(scores[q]), boxes[q], mask))
        return results

    def _category(self, class_id: int) -> str | None:
        name = self.id2label.get(class_id, f"LABEL_{class_id}")
        if name == "N/A":
            return None
        if name in self.label_map:
            mapped = self.label_map[name]
            if mapped is None:
                return None
            name = mapped
        if self.categories is not None and name not in self.categories:
            return None
        return name

    # -- detector ---------------------------------------------------------------------------------

    def detect(self, frame: CameraFrame) -> list[Detection]:
        detections = []
        for category, score, box, mask in self.predict(frame.rgb):
            if mask is None or int(mask.sum()) < self.min_pixels:
                mask = mask_from_box_and_depth(frame, box)
            if int(mask.sum()) < self.min_pixels:
                continue
            pixel_box = tuple(int(round(v)) for v in box)
            detection = detection_from_mask(frame, category, mask, score, pixel_box, self.grasp)  # type: ignore[arg-type]
            if detection is not None:
                detections.append(detection)
        return detections


def _labels_of(model: Any) -> dict[int, str]:
    """The model's class names; COCO's when the config carries only placeholders (LABEL_k)."""
    id2label = {int(k): str(v) for k, v in (getattr(model.config, "id2label", None) or {}).items()}
    if not id2label or all(v.startswith("LABEL_") for v in id2label.values()):
        return dict(COCO_ID2LABEL)
    return id2label


def tiny_detr(num_queries: int = 5, seed: int = 0, segmentation: bool = False) -> Any:
    """A tiny randomly initialised DETR (ResNet backbone from transformers' own config, no download).

    For tests and the benchmark: it exercises the real model code, shapes and post-processing;
    its predictions are random unless its heads are set by hand.
    """
    torch = _torch()
    from transformers import DetrConfig, DetrForObjectDetection, DetrForSegmentation, ResNetConfig

    backbone = ResNetConfig(embedding_size=8, hidden_sizes=[8, 8, 16, 16], depths=[1, 1, 1, 1],
                            layer_type="basic",
                            out_features=["stage1", "stage2", "stage3", "stage4"] if segmentation else ["stage4"])
    config = DetrConfig(use_timm_backbone=False, use_pretrained_backbone=False,
                        backbone_config=backbone,
                        num_queries=num_queries, d_model=16, encoder_layers=1, decoder_layers=1,
                        encoder_attention_heads=8, decoder_attention_heads=8, encoder_ffn_dim=32, decoder_ffn_dim=32,
                        num_labels=len(COCO_ID2LABEL), id2label=dict(COCO_ID2LABEL),
                        label2id={v: k for k, v in COCO_ID2LABEL.items() if v != "N/A"})
    torch.manual_seed(seed)
    cls = DetrForSegmentation if segmentation else DetrForObjectDetection
    return cls(config).eval()


def rig_tiny_detr(model: Any, box_cxcywh: Sequence[float], class_id: int) -> Any:
    """Set a tiny DETR's heads so that every query predicts ``class_id`` in ``box_cxcywh`` (normalised).

    Why: a random model predicts nothing useful, but the adapter's box conversion, label mapping,
    thresholds and depth masks must be checked on real model outputs. The heads are shared by all
    queries, so every query says the same; the score is about 1.
    """
    torch = _torch()
    head = model.detr if hasattr(model, "detr") and hasattr(model.detr, "class_labels_classifier") else model
    if not hasattr(head, "class_labels_classifier") or not hasattr(head, "bbox_predictor"):
        raise DetectorError("not a DETR model: no class and box heads to rig")
    with torch.no_grad():
        classifier = head.class_labels_classifier
        classifier.weight.zero_()
        classifier.bias.fill_(-10.0)
        classifier.bias[int(class_id)] = 10.0
        last = head.bbox_predictor.layers[-1]
        last.weight.zero_()
        box = torch.tensor(list(box_cxcywh), dtype=torch.float32).clamp(1e-4, 1 - 1e-4)
        last.bias.copy_(torch.log(box / (1 - box)))
    return model
