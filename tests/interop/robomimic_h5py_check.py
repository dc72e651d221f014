#!/usr/bin/env python3
"""Opens an rpd export (robomimic layout) with h5py and checks every key and shape that
robomimic's dataset code reads (robomimic/utils/dataset.py SequenceDataset, file_utils.py
get_env_metadata_from_dataset / get_shape_metadata_from_dataset / get_demos_for_filter_key,
scripts/get_dataset_info.py), plus rpd's own per-sample datasets.

    /usr/bin/python3 robomimic_h5py_check.py demos.hdf5 [EXPECTED_DEMOS]

Exit 0 and a summary line when the file is good; 1 and the first problem otherwise.
"""
import json
import sys

import h5py
import numpy as np


def fail(message):
    print("robomimic_h5py_check: " + message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def main():
    path = sys.argv[1]
    expected = int(sys.argv[2]) if len(sys.argv) > 2 else None
    f = h5py.File(path, "r")
    check("data" in f, "no group data")
    data = f["data"]
    # file_utils.get_env_metadata_from_dataset
    env = json.loads(data.attrs["env_args"])
    for key in ("env_name", "type", "env_kwargs"):
        check(key in env, "env_args lacks " + key)
    kwargs = env["env_kwargs"]
    check(isinstance(kwargs, dict), "env_kwargs is not a dict")
    for key in ("scenario", "robot", "sample_rate_hz", "joints", "objects"):
        check(key in kwargs, "env_kwargs lacks " + key)
    joints, objects = kwargs["joints"], kwargs["objects"]
    widths = {"robot0_eef_pos": 3, "robot0_eef_quat": 4, "robot0_gripper_qpos": 2,
              "robot0_joint_pos": len(joints), "object": 7 * len(objects)}
    # SequenceDataset.load_demo_info: every key of data is demo_<int>, sorted by that int
    demos = list(data.keys())
    order = np.argsort([int(d[5:]) for d in demos])
    demos = [demos[i] for i in order]
    check(expected is None or len(demos) == expected,
          "%d demos, expected %s" % (len(demos), expected))
    total = 0
    for ep in demos:
        demo = data[ep]
        n = int(demo.attrs["num_samples"])
        check(n >= 1, ep + ": num_samples < 1")
        total += n
        # get_shape_metadata_from_dataset: actions are (B, D)
        actions = demo["actions"]
        check(actions.ndim == 2 and actions.shape == (n, 7), ep + ": actions shape %s" %
              (actions.shape,))
        check(actions.dtype == np.float64, ep + ": actions dtype " + str(actions.dtype))
        a = actions[()]
        # get_dataset_info.py: actions in [-1, 1]
        check(np.all(np.abs(a) <= 1.0), ep + ": actions outside [-1, 1]")
        check(set(np.unique(a[:, 6])) <= {-1.0, 1.0}, ep + ": grip action not -1/+1")
        # load_dataset_in_memory: dataset_keys as float32, (n,) or (n, D)
        for key, shape in (("rewards", (n,)), ("dones", (n,)),
                           ("states", (n, len(joints) + 1 + 7 * len(objects)))):
            check(key in demo and demo[key].shape == shape, ep + ": " + key + " shape")
            demo[key][()].astype("float32")
        check(demo["dones"][-1] == 1 and demo["rewards"][-1] == 1.0, ep + ": last sample not done")
        check(np.all(demo["dones"][:-1] == 0), ep + ": done before the end")
        # obs and next_obs: the same keys, (n, D), float
        for prefix in ("obs", "next_obs"):
            group = demo[prefix]
            check(set(group.keys()) == set(widths),
                  ep + "/" + prefix + ": keys " + ", ".join(sorted(group.keys())))
            for key, width in widths.items():
                values = group[key]
                check(values.shape == (n, width), "%s/%s/%s: shape %s, expected %s" %
                      (ep, prefix, key, values.shape, (n, width)))
                check(values.dtype.kind == "f", "%s/%s/%s: not float" % (ep, prefix, key))
                values[()].astype("float32")
            quats = [group["robot0_eef_quat"][()]]
            poses = group["object"][()].reshape(n, len(objects), 7)
            quats += [poses[:, m, 3:7] for m in range(len(objects))]
            for q in quats:
                check(np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-9),
                      ep + "/" + prefix + ": not unit quaternions")
        for key in widths:
            obs, nxt = demo["obs"][key][()], demo["next_obs"][key][()]
            check(np.array_equal(nxt[:-1], obs[1:]) and np.array_equal(nxt[-1], obs[-1]),
                  ep + ": next_obs/" + key + " is not obs one sample later")
        # rpd's per-sample datasets
        extra = demo["rpd"]
        check(extra["t"].shape == (n,) and np.all(np.diff(extra["t"][()]) > 0), ep + ": rpd/t")
        check(extra["grip_counts"].shape == (n,), ep + ": rpd/grip_counts")
        labels = extra["bo_label"][()]
        check(labels.dtype == np.int8 and labels.shape == (n,), ep + ": rpd/bo_label dtype/shape")
        check(np.all((labels >= -1) & (labels <= 4)), ep + ": rpd/bo_label out of range")
        check(extra["group"].dtype == np.int32 and extra["group"].shape == (n,), ep + ": rpd/group")
    check(int(data.attrs["total"]) == total, "total %d, the demos hold %d" %
          (int(data.attrs["total"]), total))
    # file_utils.get_demos_for_filter_key
    masks = {}
    for key in ("train", "valid"):
        check("mask/" + key in f, "no mask/" + key)
        raw = np.array(f["mask/" + key][:])
        check(raw.dtype.kind == "S", "mask/" + key + " is not a byte-string array")
        masks[key] = [e.decode("utf-8") for e in raw]
    check(not set(masks["train"]) & set(masks["valid"]), "train and valid overlap")
    check(set(masks["train"]) | set(masks["valid"]) == set(demos), "the masks miss demos")
    print("robomimic_h5py_check: %s: %d demos, %d samples, obs keys %s, train %d, valid %d" %
          (path, len(demos), total, ", ".join(sorted(widths)), len(masks["train"]),
           len(masks["valid"])))


if __name__ == "__main__":
    main()
