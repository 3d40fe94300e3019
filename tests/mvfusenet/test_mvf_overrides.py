"""``--set KEY=VALUE`` on a configuration (mvfusenet.overrides), through TrainOptions and the CLI."""

from __future__ import annotations

import json

import pytest

from mvfusenet.checkpoint import load_checkpoint, save_checkpoint
from mvfusenet.config import get_config
from mvfusenet.data import uniform_elevation
from mvfusenet.model import MVFuseNet
from mvfusenet.overrides import apply_overrides
from mvfusenet.training.options import TrainOptions
from simlidar.errors import InputError

TINY = get_config("tiny")


def test_each_kind_of_value_is_read_as_its_field():
    c = apply_overrides(
        TINY,
        ["loss.box_weight=0.5", "decode.pre_nms_top_k=50", "signal_channel=true", "loss.centre_target=cell",
         "decode.nms_iou=0.2,0.1,0.3", "loss.smooth_l1_beta=0.111, 1, 1", "loss.box_weight=0.25"],
    )  # fmt: skip
    assert c.loss.box_weight == 0.25  # the last of a key wins
    assert c.decode.pre_nms_top_k == 50 and isinstance(c.decode.pre_nms_top_k, int)
    assert c.signal_channel is True and c.map_inputs == TINY.map_channels + 1
    assert c.loss.centre_target == "cell"
    assert c.decode.nms_iou == (0.2, 0.1, 0.3)
    assert c.loss.smooth_l1_beta == (0.111, 1.0, 1.0)
    assert c.rv == TINY.rv and c.backbone == TINY.backbone  # nothing else moved
    assert apply_overrides(TINY, []) is TINY


@pytest.mark.parametrize(
    "assignment, message",
    [
        ("loss.box_weigth=1", "--set loss.box_weigth: unknown key 'box_weigth'; known here: focal_gamma"),
        ("los.box_weight=1", "--set los.box_weight: unknown key 'los'"),
        ("loss=1", "--set loss: 'loss' is a table; set one of its keys: loss.focal_gamma"),
        ("num_sweeps.x=1", "--set num_sweeps.x: 'num_sweeps' is a value, not a table"),
        ("loss.box_weight=heavy", "--set loss.box_weight: expected a float, got 'heavy'"),
        ("decode.pre_nms_top_k=1.5", "--set decode.pre_nms_top_k: expected an int, got '1.5'"),
        ("signal_channel=yes", "--set signal_channel: expected true or false, got 'yes'"),
        ("loss.focal_alpha=2", "--set loss.focal_alpha: loss.focal_alpha must be in [0, 1]"),
        (
            "loss.smooth_l1_beta=0.1,1",
            "--set loss.smooth_l1_beta: loss.smooth_l1_beta needs one value per detection class (3), got 2",
        ),
        ("decode.nms_iou=0.1", "--set decode.nms_iou: decode.nms_iou needs one threshold per class"),
        ("loss.box_weight", "--set 'loss.box_weight': expected KEY=VALUE"),
        ("=3", "--set '=3': expected KEY=VALUE"),
    ],
)
def test_bad_settings_name_the_key(assignment, message):
    with pytest.raises(InputError) as exc:
        apply_overrides(TINY, [assignment])
    assert str(exc.value).startswith(message)


def test_a_per_class_beta_survives_a_checkpoint(tmp_path):
    config = apply_overrides(TINY, ["loss.smooth_l1_beta=0.111,1,1"])
    save_checkpoint(tmp_path / "m.pt", MVFuseNet(config, uniform_elevation(32)))
    assert load_checkpoint(tmp_path / "m.pt").config == config  # weights_only=True: the tuple comes back a tuple


def test_train_options_apply_them_and_a_resume_must_keep_them(tmp_path):
    def options(**kw):
        return TrainOptions(data=(tmp_path / "a",), val=tmp_path / "b", out=tmp_path / "run", steps=3, **kw)

    assert options(overrides=("loss.box_weight=0.5",)).model_config().loss.box_weight == 0.5
    with pytest.raises(InputError, match=r"--set loss\.nope"):
        options(overrides=("loss.nope=1",))  # refused when the options are made, before any work
    saved = json.loads(options().to_json())
    del saved["overrides"]  # options.json of a run from before --set
    assert options().differences(json.dumps(saved)) == []
    assert options(overrides=("loss.box_weight=0.5",)).differences(json.dumps(saved)) == ["overrides"]
    heavier = options(overrides=("loss.box_weight=0.5",))
    assert heavier.differences(heavier.to_json()) == []


def test_the_cli_refuses_a_bad_setting_before_any_work(mvf_cli, tmp_path):
    result = mvf_cli(
        "train", "--data", tmp_path / "missing", "--val", tmp_path / "missing", "--out", tmp_path / "run",
        "--steps", 1, "--set", "loss.box_weigth=1",
    )  # fmt: skip
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        "mvfusenet: error: --set loss.box_weigth: unknown key 'box_weigth'; known here: focal_gamma, focal_alpha, "
        "box_weight, smooth_l1_beta, gt_laplace_scale, trajectory_weight, centre_target, gaussian_overlap, "
        "gaussian_min_radius, negative_power"
    ]
    assert not (tmp_path / "run").exists()
