"""The design dataset (features, decoding, mirroring), the autoencoders against train_latent, the
latent models, and a search driven from Python through SearchRun's ask/tell and lego.objective
against the evaluations design_robot makes."""
import os

import numpy as np
import pytest

import lego
from conftest import program, run, shared, source


@pytest.fixture(scope="module")
def screw():
    return lego.load_dataset("screw")


def test_dataset_is_the_csv(screw):
    with open(source("data", "robots_screw.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f]
    assert screw.header == header and screw.ids == [r[0] for r in rows]
    np.testing.assert_array_equal(screw.values, [[float(v) for v in r[1:]] for r in rows])
    assert lego.load_dataset("dh").values.shape == (len(rows), 105)
    assert len(lego.slot_names) == 30 and lego.slot_names[0] == "torso_0"
    with pytest.raises(ValueError, match="kind is 'screw' or 'dh'"):
        lego.load_dataset("joints")


def test_decode_and_mirror(screw):
    for i, robot in enumerate(screw.ids):
        x = screw.values[i]
        d = lego.decode_screw(x)
        assert d.n_tot == lego.screw_n_tot(x) == d.model.num_joints
        row = lego.dataset_design(robot)
        np.testing.assert_array_equal(row.model.joint_axes(), d.model.joint_axes())
        # The left arm is the mirror image of the right: every l_ joint's axis and anchor.
        names = d.model.joint_names
        for j, name in enumerate(names):
            if name.startswith("l_"):
                k = names.index("r_" + name[2:])
                np.testing.assert_array_equal(d.model.joint_axes()[:, j], lego.mirror_point(d.model.joint_axes()[:, k]))
                np.testing.assert_array_equal(d.model.joint_anchors()[:, j], lego.mirror_point(d.model.joint_anchors()[:, k]))
    np.testing.assert_array_equal(lego.mirror_screw_slot([1, 2, 3, 4, 5, 6]), [1, -2, 3, 4, -5, 6])
    np.testing.assert_array_equal(lego.mirror_dh_slot([1, 2, 3, 4, 5]), [-1, 2, 3, -4, 5])
    assert lego.decode_dh(lego.load_dataset("dh").values[0]).n_tot > 0
    with pytest.raises(ValueError, match="expected 120 values, got 3"):
        lego.decode_screw(np.zeros(3))
    with pytest.raises(ValueError, match="NaN or inf"):
        lego.decode_screw(np.full(120, np.nan))


def test_features_of_a_robot_file_are_its_dataset_row(screw):
    robot = shared("robots", "apollo", "apptronik_apollo.xml")
    f = lego.encode_screw(robot)
    np.testing.assert_allclose(f.vector(), screw.values[screw.ids.index("apollo")], rtol=0, atol=1e-12)
    assert f.slots.shape == (30, 6) and len(f.valid) == 30 and f.scale > 0 and f.full_vector().shape == (180,)
    np.testing.assert_allclose(f.dh_vector(), lego.load_dataset("dh").values[screw.ids.index("apollo")], atol=1e-9)
    assert 0 <= f.arm_asymmetry() < 0.05


def test_autoencoder_is_train_latent(screw, work):
    out = os.path.join(work, "cli")
    run([program("train_latent"), "--out", out, "--epochs", 30, "--seed", 3])
    ae = lego.Autoencoder(120, 2)
    history = ae.train(screw.values, epochs=30, seed=3)
    assert len(history["reconstruction"]) == 30 and len(history["isometric"]) == 30
    ae.save(os.path.join(work, "model.txt"))
    with open(os.path.join(out, "model.txt"), "rb") as a, open(os.path.join(work, "model.txt"), "rb") as b:
        assert a.read() == b.read()  # the same weights, to the bit
    loaded = lego.Autoencoder.load(os.path.join(out, "model.txt"))
    Z = ae.encode(screw.values)
    assert Z.shape == (len(screw.ids), 2)
    np.testing.assert_array_equal(loaded.encode(screw.values), Z)
    np.testing.assert_array_equal(ae.encode(np.asfortranarray(screw.values)), Z)
    np.testing.assert_array_equal(ae.encode(screw.values[0]), Z[:1])
    X = ae.decode(Z)
    assert X.shape == (len(screw.ids), 120)
    np.testing.assert_array_equal(ae.decode(Z.astype(np.float32)), ae.decode(Z.astype(np.float32).astype(np.float64)))
    with pytest.raises(ValueError, match=r"expected samples x 120"):
        ae.encode(np.zeros((3, 105)))
    with pytest.raises(ValueError, match=r"\(105, 3\)"):
        lego.Autoencoder(105, 3)
    with pytest.raises(lego.ParseError) as e:
        lego.Autoencoder.load(os.path.join(out, "model.txt"), 120, 3)
    assert e.value.file.endswith("model.txt")


def test_latent_models_and_codes(screw):
    models = lego.train_latent_models(methods=["screw_isoae"], epochs=50)
    codes = models.codes("screw_isoae")
    assert codes.shape == (len(screw.ids), 2)
    np.testing.assert_array_equal(codes, models.screw_isoae.encode(screw.values))
    np.testing.assert_array_equal(models.vector("screw_isoae", codes[0]), models.screw_isoae.decode(codes[:1])[0])
    np.testing.assert_array_equal(models.codes("baseline"), screw.values)
    with pytest.raises(ValueError, match="carry no codes"):
        models.codes("dh_isoae")
    with pytest.raises(ValueError, match="unknown method 'vae'"):
        models.codes("vae")


def test_search_run_from_python_is_design_robots_search(work):
    """VOO driven through ask/tell over the paper's latent space, scored with lego.objective, makes the
    evaluations design_robot makes with the same seed (evaluations.csv holds 17 digits: exact)."""
    out = os.path.join(work, "cli")
    run([program("design_robot"), "--motion", "wave", "--seeds", 1, "--evaluations", 20, "--quiet", "--out", out])
    with open(os.path.join(out, "evaluations.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f]
    J, z1, z2 = (header.index(c) for c in ("J", "z1", "z2"))
    models = lego.train_latent_models(methods=["screw_isoae"])
    motion = lego.load_motion("wave")
    voo = lego.paper_voo_options()
    search = lego.SearchRun("voo", [-15, -15], [15, 15], 20, voo)
    rng = lego.Rng(lego.Rng.derive_seed(123456789, 0))
    seen = []
    while not search.done:
        batch = search.ask(rng)
        values = [lego.objective(lego.decode_screw(models.vector("screw_isoae", z)), motion, weights=[1.0]).value for z in batch]
        search.tell(values)
        seen += [(z, v) for z, v in zip(batch, values)]
    assert len(seen) == len(rows) == 20
    for (z, v), row in zip(seen, rows):
        assert (z[0], z[1], v) == (float(row[z1]), float(row[z2]), float(row[J]))
    r = search.result()
    assert r.points.shape == (20, 2) and r.best_value == min(v for _, v in seen) and r.failures == 0
    with pytest.raises(ValueError, match="budget is spent"):
        search.ask(rng)
    with pytest.raises(ValueError, match="algorithm is 'voo' or 'cmaes'"):
        lego.SearchRun("grid", [0], [1], 5)
    with pytest.raises(ValueError, match="lower < upper"):
        lego.SearchRun("cmaes", [1, 0], [0, 1], 5)


def test_cmaes_run_is_deterministic():
    def f(x):
        return float(((x - 0.3) ** 2).sum())

    results = []
    for _ in range(2):
        s = lego.SearchRun("cmaes", [-1, -1, -1], [1, 1, 1], 60)
        rng = lego.Rng(7)
        while not s.done:
            batch = s.ask(rng)
            assert batch.shape[1] == 3 and np.all(np.abs(batch) <= 1)
            s.tell([f(x) for x in batch])
        results.append(s.result())
    np.testing.assert_array_equal(results[0].points, results[1].points)
    assert results[0].best_value < 0.05


def test_objective_of_a_vector_is_that_of_its_design(screw):
    x = screw.values[screw.ids.index("g1")]
    motions = [lego.load_motion("wave"), "dance"]
    a = lego.objective(x, motions, weights=[1.0, 2.0])
    b = lego.objective(lego.decode_screw(x), motions, weights=[1.0, 2.0])
    assert a.ok and a.value == b.value and a.n_tot == lego.screw_n_tot(x)
    assert a.value == pytest.approx(a.motions[0].pa_mpjpe_mm + 2 * a.motions[1].pa_mpjpe_mm + 3.5 * a.n_tot, rel=1e-15)
    bad = lego.objective(np.full(120, 1e300), "wave")
    assert not bad.ok and bad.value == np.inf and bad.failure
    assert "one weight per motion" in lego.objective(x, motions, weights=[1.0]).failure  # a vector never raises
    with pytest.raises(ValueError, match="one weight per motion"):
        lego.objective(lego.decode_screw(x), motions, weights=[1.0])
    f = lego.objective(lego.decode_screw(x), "wave", feasibility=True, lambda_collision=1.0)
    assert f.ok and f.value >= f.pa_mpjpe_sum_mm + 3.5 * f.n_tot


def test_torque_budgets_make_the_torque_term_a_ratio(screw):
    """With torque_budgets the torque term is the peak torque ratio to the dataset's budgets: lambda_torque
    weighs the ratio, and lambda_torque = 0 leaves J as it was."""
    d = lego.decode_screw(screw.values[screw.ids.index("g1")])
    plain = lego.objective(d, "dance")
    t = lego.objective(d, "dance", torques=True, torque_budgets=True)
    assert t.ok and t.value == plain.value
    assert 0 < t.peak_torque_ratio == t.motions[0].peak_torque_ratio
    assert t.peak_torque > 0
    w = lego.objective(d, "dance", torques=True, torque_budgets=True, lambda_torque=20.0)
    assert w.value == pytest.approx(plain.value + 20 * t.peak_torque_ratio, rel=1e-14)
    n = lego.objective(d, "dance", torques=True, lambda_torque=20.0)  # without budgets: N m
    assert n.peak_torque_ratio == 0 and n.value == pytest.approx(plain.value + 20 * t.peak_torque, rel=1e-14)
