"""A generated dataset, the reader and the writer agree with the frame schema (simlidar.schema)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import simlidar.dataset as dataset
from simlidar import schema
from simlidar.dataset.format import DERIVED_FROM, STORED_ARRAYS
from simlidar.dataset.reader import DERIVATIONS, Frame, frame_arrays, stored_names
from simlidar.dataset.shardfile import ShardReader
from simlidar.dataset.writer import ENCODINGS, FrameShardWriter

READ = [a.name for a in schema.READER_ARRAYS]
DOCS = Path(__file__).resolve().parents[3] / "docs" / "dataset-format.md"


def test_every_shard_stores_what_the_schema_says_for_its_version(sensor_dataset):
    ds = dataset.open(sensor_dataset)
    h, w = ds.sensor.shape
    assert ds.version == dataset.FORMAT_VERSION == 3
    assert ds.has_self_return  # a preset's sensor: the ego's body on, its self-returns stored too
    specs = STORED_ARRAYS[3] + schema.EGO_BODY
    shards = sorted(sensor_dataset.rglob("shard-*.blosc"))
    assert len(shards) == 4
    for path in shards:
        with ShardReader(path) as shard:
            for i in range(len(shard)):
                # the index lists a frame's arrays by name, sorted (ShardWriter writes them so)
                assert shard.names(i) == sorted(a.name for a in specs), (path, i)
                arrays = shard.read(i, shard.names(i))
                n, s = len(arrays["boxes"]), len(arrays["signal_state"])
                for a in specs:
                    assert a.check(arrays[a.name], h, w, n, s) is None, (path, i, a.name)


def test_the_reader_gives_exactly_the_schema(sensor_dataset):
    ds = dataset.open(sensor_dataset)
    h, w = ds.sensor.shape
    for i in range(len(ds)):
        arrays = ds.read(i, READ)
        n, s = len(arrays["boxes"]), len(arrays["signal_state"])
        assert list(arrays) == READ
        for a in schema.READER_ARRAYS:
            assert a.check(arrays[a.name], h, w, n, s) is None, (i, a.name)
        frame = ds[i]
        assert [f.name for f in dataclasses.fields(Frame)] == [
            "sweep", "ego_pose", "timestamp", "labels", "map", "sequence", "index_in_sequence", "self_return", "level"
        ]  # fmt: skip
        assert isinstance(frame.labels, dataset.FrameLabels) and frame.labels.problems() == [] and len(frame) == n
        for a in schema.SWEEP:
            assert a.check(getattr(frame.sweep, a.name), h, w, n) is None, (i, a.name)
        assert schema.spec("ego_pose").check(frame.ego_pose, h, w, n) is None
        assert frame.timestamp == float(arrays["timestamp"])
        for name in schema.LABEL_NAMES:  # frame.<label> is the label, as the reader read it
            assert getattr(frame, name) is getattr(frame.labels, name)
            assert np.asarray(getattr(frame, name)).tobytes() == arrays[name].tobytes(), (i, name)


def test_labels_alone_read_no_sweep(sensor_dataset):
    ds = dataset.open(sensor_dataset)
    for i in (0, 11, len(ds) - 1):
        full, labels = ds[i], ds.labels(i)
        assert isinstance(labels, Frame) and labels.sweep is None
        assert (labels.sequence, labels.index_in_sequence, labels.timestamp) == (
            full.sequence, full.index_in_sequence, full.timestamp
        )  # fmt: skip
        assert labels.map is full.map and np.array_equal(labels.ego_pose, full.ego_pose)
        for name in schema.LABEL_NAMES:
            a, b = getattr(labels, name), getattr(full, name)
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes(), name


def test_every_derived_or_encoded_array_has_its_code():
    for version, rules in DERIVED_FROM.items():
        assert set(rules) <= set(DERIVATIONS), version
    second = schema.SECOND_RETURN  # a dual-return sensor's arrays (docs/returns.md)
    assert {a.name for a in second if a.storage_in(2).kind == "derived"} <= set(DERIVATIONS)
    assert {a.name for a in (*schema.CODEC, *second) if a.stage == "codec"} == set(ENCODINGS)


def test_an_array_a_version_lacks_reads_as_zeros():
    # a label added in a later version, read from a v2 shard: zeros of its dtype, N from a stored label
    new = schema.FrameArray("later", "|u1", ("N",), "", "labels", "a later label", storage={4: schema.STORED})
    specs = [schema.spec("timestamp"), new]
    assert stored_names(specs, 2) == ["boxes", "timestamp"]
    stored = {"timestamp": np.float64(1.0), "boxes": np.zeros((4, 7))}
    beams = (np.zeros((2, 3, 3), np.float32), np.zeros((2, 3)))
    got = frame_arrays(stored, specs, 2, beams)
    assert got["later"].dtype == np.uint8 and got["later"].tolist() == [0, 0, 0, 0]
    # the signal labels, which v2 lacks, read as no signal (S = 0): nothing needs reading to size them
    signals = [schema.spec(name) for name in schema.SIGNAL_NAMES]
    assert stored_names(signals, 2) == []
    got = frame_arrays({}, signals, 2, beams)
    assert got["signal_xyz"].shape == (0, 3) and got["signal_state"].dtype == np.uint8
    assert got["signal_lane"].shape == (0,) and got["signal_lane"].dtype.kind == "U"


def test_the_docs_table_lists_every_array_the_reader_gives():
    text = DOCS.read_text(encoding="utf-8")
    for a in schema.READER_ARRAYS:
        dtype = "str" if a.dtype == "U" else np.dtype(a.dtype).name
        assert f"| `{a.name}` | {dtype} |" in text, a.name


# -- the writer ----------------------------------------------------------------------------------------------


def _writer_frames(root: Path, rel: str) -> list[dict[str, np.ndarray]]:
    """The frames of one shard as a writer takes them: what the reader gives (the self-returns mask of a
    sensor with the ego's body on included) plus the sensor's motion."""
    ds = dataset.open(root)
    seq, shard = int(rel[4:8]), int(rel[-10:-6])
    with ShardReader(root / rel) as reader:
        motions = [reader.read(k, ["sensor_motion"])["sensor_motion"] for k in range(len(reader))]
    first = ds.sequence_frames(seq).start + shard * int(ds.manifest["frames_per_shard"])
    return [ds.read(first + k, ds.array_names) | {"sensor_motion": m} for k, m in enumerate(motions)]


@pytest.mark.parametrize(
    ("change", "culprit"),
    [
        (lambda f: f.pop("future_valid"), "missing frame array 'future_valid'"),
        (lambda f: f.update(weather=np.zeros(3)), "unknown frame array 'weather' (not in simlidar.schema)"),
        (lambda f: f.update(points=np.zeros((32, 1085, 3), np.uint32)), "unknown frame array 'points'"),
        (lambda f: f.update(range=f["range"].astype(np.float64)), "'range': dtype float64"),
        (lambda f: f.update(past=f["past"][:, 1:]), "'past': shape"),
        (lambda f: f.update(types=f["types"].astype(object)), "'types': dtype object"),
        (lambda f: f.update(valid=~f["valid"]), "valid does not come back"),
        (lambda f: f.update(signal_yaw=np.zeros(len(f["signal_xyz"]) + 2, np.float32)), "'signal_yaw': shape"),
    ],
)
def test_the_writer_refuses_a_frame_that_is_not_one(tmp_path, sensor_dataset, change, culprit):
    frame = _writer_frames(sensor_dataset, "seq-0000/shard-0001.blosc")[0]
    change(frame)
    out = tmp_path / "out"
    out.mkdir()
    writer = FrameShardWriter(out / "shard-0000.blosc", dataset.open(sensor_dataset).sensor)
    with pytest.raises(ValueError, match=culprit.replace("(", r"\(").replace(")", r"\)")):
        writer.add(frame)
    writer.abort()
    assert list(out.iterdir()) == []


def test_a_refused_frame_writes_nothing_and_the_shard_comes_back_byte_for_byte(tmp_path, sensor_dataset):
    rel = "seq-0001/shard-0000.blosc"
    frames = _writer_frames(sensor_dataset, rel)
    writer = FrameShardWriter(tmp_path / "shard.blosc", dataset.open(sensor_dataset).sensor)
    for k, frame in enumerate(frames):
        if k == 3:
            with pytest.raises(ValueError, match="'intensity'"):
                writer.add(frame | {"intensity": frame["intensity"][:-1]})
        writer.add(frame)
    writer.commit()
    assert (tmp_path / "shard.blosc").read_bytes() == (sensor_dataset / rel).read_bytes()
