#!/usr/bin/python3
"""PyTorch reference for the TDNN bank training benchmark (run with Debian's /usr/bin/python3 and
python3-torch; CPU, one thread).

Same data (the training set exported by `bench_analysis --export-training-set FILE`), same
architecture (seed Table 1: delays 10/15/15/8/8, hidden 9/10/10/8/8, one sigmoid output), same
centred windows padded with the scaled zero vector, same feature standardization (population
std), same loss (mean binary cross-entropy on logits), same optimizer (full-batch gradient descent
with momentum 0.9, rate 0.5: PyTorch's SGD form v = mu v + g, w -= rate v is the same iteration as
ours), same epochs (10000/12000/12000/10000/10000), float32. Prints one line per repetition and the
median wall time of the whole bank.
"""

import argparse
import statistics
import sys
import time

import torch

TABLE1 = [  # (name, delays, hidden, epochs), in BO identifier order
    ("transfer", 10, 9, 10000),
    ("approach", 15, 10, 12000),
    ("depart", 15, 10, 12000),
    ("grip", 8, 8, 10000),
    ("ungrip", 8, 8, 10000),
]


def read_set(path):
    sequences = {}
    with open(path) as f:
        header = f.readline().strip().split(",")
        assert header == ["sequence", "label", "dx", "dy", "dz", "grip_event", "distance"], header
        for line in f:
            fields = line.strip().split(",")
            seq, label = int(fields[0]), int(fields[1])
            sequences.setdefault(seq, ([], []))
            sequences[seq][0].append([float(v) for v in fields[2:]])
            sequences[seq][1].append(label)
    return [(torch.tensor(x, dtype=torch.float64), torch.tensor(y)) for x, y in sequences.values()]


def windows(features, mean, inv_std, delays):
    scaled = ((features - mean) * inv_std).float()
    pad = ((-mean) * inv_std).float()
    first = -(delays // 2)
    n = scaled.shape[0]
    padded = torch.cat([pad.repeat(-first, 1), scaled, pad.repeat(delays - 1 + first, 1)])
    # row t: frames t+first .. t+first+delays-1, frame-major
    return torch.stack([padded[t:t + delays].reshape(-1) for t in range(n)])


def train_bank(sequences, epochs_scale):
    all_x = torch.cat([x for x, _ in sequences])
    mean = all_x.mean(0)
    std = all_x.std(0, unbiased=False)
    inv_std = torch.where(std > 1e-12, 1.0 / std, torch.ones_like(std))
    torch.manual_seed(1)
    for k, (name, delays, hidden, epochs) in enumerate(TABLE1):
        x = torch.cat([windows(f, mean, inv_std, delays) for f, _ in sequences])
        y = torch.cat([(labels == k).float() for _, labels in sequences]).unsqueeze(1)
        model = torch.nn.Sequential(torch.nn.Linear(5 * delays, hidden), torch.nn.Tanh(),
                                    torch.nn.Linear(hidden, 1))
        opt = torch.optim.SGD(model.parameters(), lr=0.5, momentum=0.9)
        loss_fn = torch.nn.BCEWithLogitsLoss()
        for _ in range(max(1, round(epochs * epochs_scale))):
            opt.zero_grad()
            loss = loss_fn(model(x), y)
            loss.backward()
            opt.step()
    return float(loss)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("training_set")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--epochs-scale", type=float, default=1.0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    sequences = read_set(args.training_set)
    times, cpu_times = [], []
    for r in range(args.repetitions):
        start, cpu_start = time.perf_counter(), time.process_time()
        loss = train_bank(sequences, args.epochs_scale)
        times.append(time.perf_counter() - start)
        cpu_times.append(time.process_time() - cpu_start)
        print(f"torch repetition {r}: {times[-1]:.3f} s wall, {cpu_times[-1]:.3f} s CPU "
              f"(last net's final loss {loss:.4f})")
    # CPU time is the fair measure on a shared machine; wall time is printed too
    print(f"torch_median_s {statistics.median(times):.4f}")
    print(f"torch_median_cpu_s {statistics.median(cpu_times):.4f}")
    print(f"torch {torch.__version__}, threads {torch.get_num_threads()}", file=sys.stderr)


if __name__ == "__main__":
    main()
