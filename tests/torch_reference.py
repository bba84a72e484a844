#!/usr/bin/env python3
"""PyTorch peer of lego's nn module (include/lego/nn), used by tests/test_nn_torch.cpp and
benchmarks/bench_nn.cpp. Nothing here is used by lego itself.

  torch_reference.py check IN OUT
      IN (written by test_nn_torch): sizes, samples, weights in lego's flat layout, and the pairings
      (permutation, alpha) of each Adam step. OUT: losses and every gradient of the reconstruction
      term, of the isometric term and of their sum, computed with torch.autograd in float64 with the
      exact decoder Jacobian from torch.autograd.functional.jacobian(create_graph=True), and the
      weights after K torch.optim.Adam steps (lr 1e-3, defaults otherwise).

  torch_reference.py bench DATA --dtype float64|float32 [--epochs 1000 --batch 10 --latent 2
                           --iso-weight 1e-7 --seed 0 --jacobian jvp|tangent]
      Times one whole training run of the paper's autoencoder on DATA (one sample per line) with
      torch.set_num_threads(1); prints 'seconds S steps K final_loss L cpu_seconds C' (wall and
      process CPU time of the training loop alone). The exact Jacobian is taken
      as IRVAE does (jvp with the identity basis, jacobian_decoder_jvp_parallel) or, with
      --jacobian tangent, by propagating the m tangent columns through the layers explicitly.

Exit code 3 (and a message) when torch cannot be imported, so callers can skip.
"""
import sys
import time

try:
    import torch
except ImportError as exc:  # the callers skip on this exit code
    print(f"torch not available: {exc}", file=sys.stderr)
    sys.exit(3)


def read_tokens(path):
    """The file as {key: [tokens]} for lines 'key v1 v2 ...' (keys may repeat: stored as lists)."""
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts:
                out.setdefault(parts[0], []).append(parts[1:])
    return out


def make_mlp(widths, dtype):
    layers = []
    for i in range(len(widths) - 1):
        layers.append(torch.nn.Linear(widths[i], widths[i + 1]).to(dtype))
        if i + 2 < len(widths):
            layers.append(torch.nn.Tanh())
    return torch.nn.Sequential(*layers)


def linears(net):
    return [m for m in net if isinstance(m, torch.nn.Linear)]


def set_flat(net, flat):
    """Loads lego's flat layout: per layer W (out x in, column-major), then b."""
    off = 0
    with torch.no_grad():
        for lin in linears(net):
            o, i = lin.weight.shape
            lin.weight.copy_(flat[off:off + o * i].reshape(i, o).t())
            off += o * i
            lin.bias.copy_(flat[off:off + o])
            off += o
    assert off == flat.numel()


def get_flat(net, grad=False):
    parts = []
    for lin in linears(net):
        w = lin.weight.grad if grad else lin.weight
        b = lin.bias.grad if grad else lin.bias
        w = torch.zeros_like(lin.weight) if w is None else w
        b = torch.zeros_like(lin.bias) if b is None else b
        parts += [w.detach().t().reshape(-1), b.detach().reshape(-1)]
    return torch.cat(parts)


def augment(z, perm, alpha):
    return alpha.unsqueeze(1) * z + (1 - alpha.unsqueeze(1)) * z[perm]


def iso_loss_exact(dec, z_aug):
    """E[Tr G^2] / E[Tr G]^2 with J from torch.autograd.functional.jacobian (create_graph=True)."""
    t1, t2 = [], []
    for i in range(z_aug.shape[0]):
        J = torch.autograd.functional.jacobian(dec, z_aug[i], create_graph=True)  # (out, m)
        G = J.t() @ J
        t1.append(torch.trace(G))
        t2.append((G * G).sum())
    return torch.stack(t2).mean() / torch.stack(t1).mean() ** 2


def check(inp, outp):
    tok = read_tokens(inp)
    n_in, h1, h2, m = (int(v) for v in tok["sizes"][0])
    f64 = torch.float64
    x = torch.tensor([float(v) for v in tok["x"][0]], dtype=f64).reshape(-1, n_in)
    w = float(tok["iso_weight"][0][0])
    enc, dec = make_mlp([n_in, h1, h2, m], f64), make_mlp([m, h2, h1, n_in], f64)
    set_flat(enc, torch.tensor([float(v) for v in tok["enc"][0]], dtype=f64))
    set_flat(dec, torch.tensor([float(v) for v in tok["dec"][0]], dtype=f64))
    perms = [torch.tensor([int(v) for v in p]) for p in tok["perm"]]
    alphas = [torch.tensor([float(v) for v in a], dtype=f64) for a in tok["alpha"]]
    lines = []

    def put(key, values):
        lines.append(key + " " + " ".join(repr(float(v)) for v in values))

    def terms(perm, alpha):
        z = enc(x)
        recon = ((dec(z) - x) ** 2).mean()
        iso = iso_loss_exact(dec, augment(z, perm, alpha))
        return recon, iso

    params = list(enc.parameters()) + list(dec.parameters())
    for name, pick in (("recon", lambda r, i: r), ("iso", lambda r, i: i), ("total", lambda r, i: r + w * i)):
        for p in params:
            p.grad = None
        r, i = terms(perms[0], alphas[0])
        loss = pick(r, i)
        loss.backward()
        put("loss_" + name, [loss.item()])
        put("grad_" + name + "_enc", get_flat(enc, grad=True).tolist())
        put("grad_" + name + "_dec", get_flat(dec, grad=True).tolist())

    opt = torch.optim.Adam(params, lr=1e-3)
    adam_losses = []
    for k in range(1, len(perms)):
        opt.zero_grad()
        r, i = terms(perms[k], alphas[k])
        loss = r + w * i
        loss.backward()
        opt.step()
        adam_losses.append(loss.item())
    put("adam_loss", adam_losses)
    put("adam_enc", get_flat(enc).tolist())
    put("adam_dec", get_flat(dec).tolist())
    with open(outp, "w") as f:
        f.write("\n".join(lines) + "\n")


def jacobian_jvp(dec, z):
    """IRVAE's jacobian_decoder_jvp_parallel: m JVPs with the identity basis, (n, out, m)."""
    n, m = z.shape
    v = torch.eye(m, dtype=z.dtype).unsqueeze(0).repeat(n, 1, 1).reshape(-1, m)
    zr = z.repeat(1, m).reshape(-1, m)
    jv = torch.autograd.functional.jvp(dec, zr, v=v, create_graph=True)[1]
    return jv.reshape(n, m, -1).permute(0, 2, 1)


def jacobian_tangent(dec, z):
    """The same J by pushing the m tangent columns through the layers (lego's algorithm), (n, out, m)."""
    n, m = z.shape
    h = z
    t = torch.eye(m, dtype=z.dtype).expand(n, m, m)  # (n, width, m)
    lins = linears(dec)
    for k, lin in enumerate(lins):
        a = h @ lin.weight.t() + lin.bias
        t = lin.weight @ t
        if k + 1 < len(lins):
            h = torch.tanh(a)
            t = (1 - h * h).unsqueeze(2) * t
    return t


def bench(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="torch_reference.py bench")
    ap.add_argument("data")
    ap.add_argument("--dtype", choices=["float64", "float32"], default="float64")
    ap.add_argument("--epochs", type=int, default=1000)
    ap.add_argument("--batch", type=int, default=10)
    ap.add_argument("--latent", type=int, default=2)
    ap.add_argument("--iso-weight", type=float, default=1e-7)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jacobian", choices=["jvp", "tangent"], default="jvp")
    a = ap.parse_args(argv)
    torch.set_num_threads(1)
    torch.manual_seed(a.seed)
    dtype = getattr(torch, a.dtype)
    with open(a.data) as f:
        x_all = torch.tensor([[float(v) for v in line.split()] for line in f if line.strip()], dtype=dtype)
    n, n_in = x_all.shape
    enc, dec = make_mlp([n_in, 64, 32, a.latent], dtype), make_mlp([a.latent, 32, 64, n_in], dtype)
    opt = torch.optim.Adam(list(enc.parameters()) + list(dec.parameters()), lr=1e-3)
    jac = jacobian_jvp if a.jacobian == "jvp" else jacobian_tangent
    steps = 0
    loss = torch.zeros(())
    start, start_cpu = time.perf_counter(), time.process_time()
    for _ in range(a.epochs):
        order = torch.randperm(n)
        for s in range(0, n, a.batch):
            xb = x_all[order[s:s + a.batch]]
            opt.zero_grad()
            z = enc(xb)
            recon = ((dec(z) - xb) ** 2).mean()
            bs = z.shape[0]
            alpha = (torch.rand(bs, dtype=dtype) * 1.4 - 0.2).unsqueeze(1)
            z_aug = alpha * z + (1 - alpha) * z[torch.randperm(bs)]
            J = jac(dec, z_aug)
            G = J.transpose(1, 2) @ J
            tr_g = G.diagonal(dim1=1, dim2=2).sum(1)
            tr_g2 = (G * G).sum((1, 2))
            loss = recon + a.iso_weight * tr_g2.mean() / tr_g.mean() ** 2
            loss.backward()
            opt.step()
            steps += 1
    seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    print(f"seconds {seconds!r} steps {steps} final_loss {loss.item()!r} cpu_seconds {cpu!r}")


if __name__ == "__main__":
    if len(sys.argv) >= 4 and sys.argv[1] == "check":
        check(sys.argv[2], sys.argv[3])
    elif len(sys.argv) >= 3 and sys.argv[1] == "bench":
        bench(sys.argv[2:])
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
