"""underact.load and underact.Robot: the two backends agree, shapes and dtypes, batches equal
loops, array-likes, parameters, and every error with its message."""

import json
import re
import threading

import numpy
import pytest

import underact
from conftest import run_underact

ROBOTS = ["uarm2", "arm3"]  # compiled in: generated kernels without a compiler


def states(rng, robot, count):
    """count random states (q, qd) and accelerations for the three laws."""
    n, r = robot.n, robot.r
    return (rng.uniform(-numpy.pi, numpy.pi, (count, n)), rng.uniform(-3, 3, (count, n)),
            rng.uniform(-5, 5, (count, r)), rng.uniform(-5, 5, (count, n)))


def evaluations(robot, q, qd, acc, tau):
    """Every method's results at the given (one or N) states, by name."""
    out = {
        "mass_matrix": robot.mass_matrix(q),
        "bias": robot.bias(q, qd),
        "dynamics": robot.dynamics(q, qd),
        "forward_dynamics": robot.forward_dynamics(q, qd, tau),
        "braked_forward_dynamics": robot.braked_forward_dynamics(q, qd, tau),
        "tip": robot.tip(q),
        "jacobian": robot.jacobian(q),
        "jacobian_dot_qd": robot.jacobian_dot_qd(q, qd),
        "joint_torque": robot.joint_torque(q, qd, acc),
        "braked_torque": robot.braked_torque(q, qd, acc),
    }
    if robot.cartesian:
        out["cartesian_torque"] = robot.cartesian_torque(q, qd, acc)
    return out


def as_tuple(result):
    return result if isinstance(result, tuple) else (result,)


@pytest.mark.parametrize("name", ROBOTS)
def test_numeric_and_generated_agree(source_dir, rng, name):
    spec = source_dir / "robots" / f"{name}.yaml"
    gen = underact.load(spec)
    num = underact.load(spec, backend="numeric")
    assert (gen.backend, num.backend) == ("generated", "numeric")
    q, qd, acc, tau = states(rng, gen, 500)
    a, b = evaluations(gen, q, qd, acc, tau), evaluations(num, q, qd, acc, tau)
    assert a.keys() == b.keys()
    for key in a:
        for x, y in zip(as_tuple(a[key]), as_tuple(b[key])):
            if x.dtype == numpy.int32:  # the laws' statuses
                numpy.testing.assert_array_equal(x, y, err_msg=key)
            else:
                scale = max(1.0, numpy.max(numpy.abs(y)))
                numpy.testing.assert_allclose(x, y, rtol=0, atol=1e-10 * scale, err_msg=key)


@pytest.mark.parametrize("name", ["iiwa7", "spatial4"])
def test_spatial_arm_from_urdf(source_dir, rng, name):
    """A spatial URDF: both backends agree on every method, J has 6 rows (linear, angular) and
    tip_rotation is a rotation, for one state and for N."""
    spec = source_dir / "robots" / f"{name}.urdf"
    gen = underact.load(spec)
    num = underact.load(spec, backend="numeric")
    assert (gen.backend, num.backend) == ("generated", "numeric")
    assert gen.spatial and not underact.load(source_dir / "robots/uarm2.yaml").spatial
    n = gen.n
    q, qd, acc, tau = states(rng, gen, 200)
    a, b = evaluations(gen, q, qd, acc, tau), evaluations(num, q, qd, acc, tau)
    a["tip_rotation"], b["tip_rotation"] = gen.tip_rotation(q), num.tip_rotation(q)
    for key in a:
        for x, y in zip(as_tuple(a[key]), as_tuple(b[key])):
            if x.dtype == numpy.int32:
                numpy.testing.assert_array_equal(x, y, err_msg=key)
            else:
                scale = max(1.0, numpy.max(numpy.abs(y)))
                numpy.testing.assert_allclose(x, y, rtol=0, atol=1e-10 * scale, err_msg=key)
    assert a["jacobian"].shape == (200, 6, n)
    assert a["jacobian_dot_qd"].shape == (200, 6)
    assert a["tip"].shape == (200, 3)
    R = a["tip_rotation"]
    assert R.shape == (200, 3, 3)
    numpy.testing.assert_allclose(R @ R.transpose(0, 2, 1), numpy.broadcast_to(numpy.eye(3), R.shape),
                                  atol=1e-12)
    assert gen.jacobian(q[0]).shape == (6, n)
    numpy.testing.assert_array_equal(gen.jacobian(q[0]), a["jacobian"][0])


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_one_state_equals_the_command_line(source_dir, backend):
    """`underact eval` at one state: the same numbers (JSON prints round-trip exact)."""
    spec = source_dir / "robots/arm3.yaml"
    robot = underact.load(spec, backend=backend)
    q, qd, acc = [0.3, -1.1, 0.7], [0.5, 2.0, -1.5], [1.0, -2.0]
    cli = run_underact("eval", spec, "--q", "0.3,-1.1,0.7", "--qd", "0.5,2,-1.5", "--qc-dd",
                       "1,-2", "--qa-dd", "1,-2", "--xa-dd", "1,-2", "--backend", backend)
    assert cli.returncode == 0, cli.stderr
    j = json.loads(cli.stdout)
    assert robot.mass_matrix(q).tolist() == j["M"]
    assert robot.bias(q, qd).tolist() == j["b"]
    assert robot.tip(q).tolist() == j["x"]
    assert robot.jacobian(q).tolist() == j["J"]
    assert robot.jacobian_dot_qd(q, qd).tolist() == j["Jdot_qd"]
    for law in ["joint_torque", "braked_torque", "cartesian_torque"]:
        tau_a, status = getattr(robot, law)(q, qd, acc)
        assert (tau_a.tolist(), status) == (j[law]["tau"], j[law]["status"]), law


@pytest.mark.parametrize("name", ROBOTS)
@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_shapes_and_dtypes(source_dir, rng, name, backend):
    robot = underact.load(source_dir / "robots" / f"{name}.yaml", backend=backend)
    n, r, p = robot.n, robot.r, robot.p
    q, qd, acc, tau = states(rng, robot, 7)
    law = ((r,), ())
    shapes = {"mass_matrix": ((n, n),), "bias": ((n,),), "dynamics": ((n, n), (n,)),
              "forward_dynamics": ((n,),), "braked_forward_dynamics": ((r,), (p,)),
              "tip": ((3,),), "jacobian": ((3, n),), "jacobian_dot_qd": ((3,),),
              "joint_torque": law, "braked_torque": law, "cartesian_torque": law}
    one = evaluations(robot, q[0], qd[0], acc[0], tau[0])
    many = evaluations(robot, q, qd, acc, tau)
    for key, result in one.items():
        result = as_tuple(result)
        assert tuple(numpy.shape(x) for x in result) == shapes[key], key
        for x in result:
            if isinstance(x, numpy.ndarray):
                assert x.dtype == numpy.float64 and x.flags.c_contiguous, key
            else:
                assert type(x) is int, key  # a status
    for key, result in many.items():
        result = as_tuple(result)
        assert tuple(x.shape for x in result) == tuple((7, *s) for s in shapes[key]), key
        for x, s in zip(result, shapes[key]):
            assert x.dtype == (numpy.int32 if s == () else numpy.float64), key


@pytest.mark.parametrize("spec, backend, exact", [
    ("robots/arm3.yaml", "numeric", True),
    ("examples/common/myarm.yaml", "generated", False),  # loaded at run time: batched kernels
    ("robots/arm3.yaml", "generated", False),  # compiled in: the batched kernels
])
def test_a_batch_equals_its_states_one_by_one(source_dir, rng, spec, backend, exact):
    """A batch of generated kernels (compiled in or loaded at run time) runs the batched kernels
    over chunks of 256 states: equal to the one-state kernels within rounding (FMA contraction,
    another order of operations; the two backends' 1e-10), the statuses exactly; a batch of the
    numeric model gives exactly the numbers of its states one by one."""
    robot = underact.load(source_dir / spec, backend=backend)
    q, qd, acc, tau = states(rng, robot, 600)  # two whole chunks and a part
    q[300, 1:] = 0.0  # arm3 stretched: a singular state of eq. (12) among them
    many = evaluations(robot, q, qd, acc, tau)
    for k in range(len(q)):
        one = evaluations(robot, q[k], qd[k], acc[k], tau[k])
        for key in one:
            for x, y in zip(as_tuple(many[key]), as_tuple(one[key])):
                if exact or x.dtype == numpy.int32:
                    numpy.testing.assert_array_equal(x[k], y, err_msg=f"{key}, state {k}")
                else:
                    scale = max(1.0, numpy.max(numpy.abs(y)))
                    # The backends' tolerance (ill-conditioned eq. (12) states amplify rounding)
                    numpy.testing.assert_allclose(x[k], y, rtol=0, atol=1e-10 * scale,
                                                  err_msg=f"{key}, state {k}")
    if robot.name == "arm3":
        assert many["cartesian_torque"][1][300] == 1


def test_a_singular_state_has_status_one(source_dir):
    """eq. (12) on arm3 with the arm stretched (q2 = q3 = 0): J is singular in (x, y)."""
    robot = underact.load(source_dir / "robots/arm3.yaml")
    assert robot.cartesian == ("x", "y")
    tau_a, status = robot.cartesian_torque([0.4, 0.0, 0.0], [0, 0, 0], [1.0, 1.0])
    assert status == 1 and tau_a.tolist() == [0.0, 0.0]
    q = numpy.array([[0.4, 0.0, 0.0], [0.4, 0.5, -0.3]])
    tau_a, status = robot.cartesian_torque(q, numpy.zeros((2, 3)), numpy.ones((2, 2)))
    assert status.tolist() == [1, 0]


def test_array_likes_are_converted(source_dir, rng):
    robot = underact.load(source_dir / "robots/arm3.yaml")
    q = rng.uniform(-1, 1, (6, 3))
    expected = robot.mass_matrix(q)
    numpy.testing.assert_array_equal(robot.mass_matrix(q.tolist()), expected)  # lists
    numpy.testing.assert_array_equal(robot.mass_matrix(numpy.asfortranarray(q)), expected)
    numpy.testing.assert_array_equal(robot.mass_matrix(numpy.hstack([q, q])[:, :3]), expected)
    numpy.testing.assert_array_equal(robot.mass_matrix(q.astype(numpy.float32)),
                                     robot.mass_matrix(q.astype(numpy.float32).astype(float)))
    numpy.testing.assert_array_equal(robot.mass_matrix((1, 2, 3)), robot.mass_matrix([1., 2., 3.]))
    assert robot.mass_matrix(numpy.zeros((0, 3))).shape == (0, 3, 3)


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_non_finite_states_give_non_finite_results_or_status_one(source_dir, backend):
    robot = underact.load(source_dir / "robots/uarm2.yaml", backend=backend)
    assert numpy.isnan(robot.mass_matrix([0.0, numpy.nan])).any()  # M(q2): link 1's frame
    assert numpy.isnan(robot.forward_dynamics([0.0, numpy.nan], [0, 0], [0, 0])).all()
    assert numpy.isnan(robot.joint_torque([0.0, 0.1], [0, numpy.nan], [1.0])[0]).all()
    # A non-finite M_pd fails the singularity test (its determinant is NaN): status 1, zero.
    tau_a, status = robot.joint_torque([0.0, numpy.inf], [0, 0], [1.0])
    assert (tau_a.tolist(), status) == ([0.0], 1)
    # The same in a batch (the batched kernels: a failed guard zeroes that state only).
    q = numpy.array([[0.0, numpy.inf], [0.0, numpy.nan], [0.1, 0.2]])
    tau_a, status = robot.joint_torque(q, numpy.zeros((3, 2)), numpy.ones((3, 1)))
    assert status.tolist() == [1, 1, 0] and tau_a[:2].tolist() == [[0.0], [0.0]]
    numpy.testing.assert_allclose(tau_a[2], robot.joint_torque(q[2], [0, 0], [1.0])[0],
                                  rtol=1e-14)


def test_shape_errors_name_the_argument(source_dir):
    robot = underact.load(source_dir / "robots/uarm2.yaml")
    cases = [
        (lambda: robot.mass_matrix([1, 2, 3]), "q: expected shape (2,) or (N, 2), got (3,)"),
        (lambda: robot.mass_matrix(numpy.zeros((4, 3))),
         "q: expected shape (2,) or (N, 2), got (4, 3)"),
        (lambda: robot.mass_matrix(numpy.zeros((2, 2, 2))),
         "q: expected shape (2,) or (N, 2), got (2, 2, 2)"),
        (lambda: robot.mass_matrix(1.0), "q: expected shape (2,) or (N, 2), got ()"),
        (lambda: robot.bias([0, 0], [0, 0, 0]), "qd: expected shape (2,) or (N, 2), got (3,)"),
        (lambda: robot.bias(numpy.zeros((5, 2)), numpy.zeros((4, 2))),
         "qd: has 4 states, q has 5"),
        (lambda: robot.bias(numpy.zeros((5, 2)), [0, 0]),
         "qd: is one state while q is a batch: give one state or N states for all"),
        (lambda: robot.joint_torque([0, 0], [0, 0], [1, 2]),
         "qc_dd: expected shape (1,) or (N, 1), got (2,)"),
        (lambda: robot.forward_dynamics([0, 0], [0, 0], [1]),
         "tau: expected shape (2,) or (N, 2), got (1,)"),
        (lambda: robot.mass_matrix("ab"), "q: expected an array of numbers, got a str"),
        (lambda: robot.mass_matrix([[1, 2], [3]]), "q: expected an array of numbers, got a list"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert str(e.value) == message


def test_cartesian_torque_needs_n_at_most_3(source_dir):
    robot = underact.load(source_dir / "tests/specs/tchain4.yaml", backend="numeric")
    assert robot.cartesian == ()
    with pytest.raises(ValueError) as e:
        robot.cartesian_torque([0] * 4, [0] * 4, [0] * robot.r)
    assert str(e.value) == "cartesian_torque: robot 'tchain4' has no Cartesian law (n = 4 > 3)"


def test_names_and_partition(source_dir):
    robot = underact.load(source_dir / "robots/arm3.yaml")
    assert (robot.name, robot.n, robot.r, robot.p) == ("arm3", 3, 2, 1)
    assert robot.file == str(source_dir / "robots/arm3.yaml")
    assert robot.joint_names == ("q1", "q2", "q3")
    assert (robot.actuated, robot.passive, robot.controlled) == (("q1", "q2"), ("q3",),
                                                                 ("q1", "q3"))
    assert repr(robot) == "<underact.Robot 'arm3' n=3 r=2 backend=generated>"


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_parameters_can_be_read_and_set(source_dir, rng, backend):
    robot = underact.load(source_dir / "robots/uarm2.yaml", backend=backend)
    p = robot.params
    assert list(p) == ["mass", "inertia", "length", "com", "gravity"]
    assert p["mass"].tolist() == [1.06, 0.29] and p["gravity"].tolist() == [0.0, -9.81]
    p["mass"][0] = 99.0  # a copy: the robot keeps its own
    assert robot.params["mass"][0] == 1.06
    q, qd = rng.uniform(-2, 2, (20, 2)), rng.uniform(-2, 2, (20, 2))
    M, b = robot.dynamics(q, qd)
    # M and b are linear in the masses and inertias together (docs/reproduction.md, "The
    # equations as printed").
    robot.params = {"mass": [2.12, 0.58], "inertia": numpy.array([0.062, 0.04])}
    M2, b2 = robot.dynamics(q, qd)
    numpy.testing.assert_allclose(M2, 2 * M, rtol=1e-14)
    numpy.testing.assert_allclose(b2, 2 * b, rtol=1e-14, atol=1e-14)
    robot.params = {"gravity": [0.0, 0.0]}
    assert robot.params["mass"].tolist() == [2.12, 0.58]  # the other keys kept
    numpy.testing.assert_allclose(robot.bias(q, numpy.zeros((20, 2))), 0.0, atol=0)


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_the_regressor_times_pi_is_the_inverse_dynamics(source_dir, rng, backend):
    """robot.regressor(q, qd, qdd): (N, n, 6 n) arrays, Y pi = M qdd + b plus friction with pi
    of uarm2's parameters (docs/identification.md, "The parameter vector")."""
    robot = underact.load(source_dir / "robots/uarm2.yaml", backend=backend)
    q, qd, qdd = (rng.uniform(-2, 2, (30, 2)) for _ in range(3))
    Y = robot.regressor(q, qd, qdd)
    assert Y.shape == (30, 2, 12) and Y.dtype == numpy.float64
    assert robot.regressor(q[0], qd[0], qdd[0]).shape == (2, 12)
    p = robot.params
    fv, fc = [0.3, 0.1], [0.2, 0.05]
    pi = []
    for i in range(2):
        m, c = p["mass"][i], p["com"][i]
        pi += [m, m * c, 0.0, p["inertia"][i] + m * c * c, fv[i], fc[i]]
    M, b = robot.dynamics(q, qd)
    tau = numpy.einsum("kij,kj->ki", M, qdd) + b + numpy.array(fv) * qd + numpy.array(fc) * numpy.sign(qd)
    numpy.testing.assert_allclose(Y @ numpy.array(pi), tau, rtol=0, atol=1e-10 * abs(tau).max())


def test_bad_parameters_are_refused_and_change_nothing(source_dir):
    robot = underact.load(source_dir / "robots/uarm2.yaml")
    before = robot.mass_matrix([0.3, 0.4])
    cases = [
        ({"mass": [1.0, -0.29]}, "params['mass'][1]: must be positive and at most 1000000, got -0.29"),
        ({"inertia": [0.0, 1.0]}, "params['inertia'][0]: must be positive and at most 1000000, got 0"),
        ({"com": [0.1, numpy.nan]}, "params['com'][1]: must be within ±1000, got nan"),
        ({"length": [2000.0, 1.0]}, "params['length'][0]: must be within ±1000, got 2000"),
        ({"com": [-1e4, 0.1]}, "params['com'][0]: must be within ±1000, got -10000"),
        ({"gravity": [0.0, -1e4]}, "params['gravity'][1]: must be within ±1000, got -10000"),
        ({"mass": [1.0]}, "params['mass']: expected 2 numbers"),
        ({"mass": [2.0, 2.0], "masses": [1.0, 1.0]},
         "params: unknown key 'masses' (expected mass, inertia, length, com, gravity)"),
    ]
    for values, message in cases:
        with pytest.raises(ValueError) as e:
            robot.params = values
        assert str(e.value) == message
    numpy.testing.assert_array_equal(robot.mass_matrix([0.3, 0.4]), before)


SIGNED_ARM = """\
name: tsigned2
gravity: [0.8, -9.7]
joints:
  - name: q1
    actuated: true
    zero_offset_deg: -30
    link: {mass: 1.06, inertia: 0.031, length: [-0.1, 0.26], com: [-0.05, 0.02]}
  - name: q2
    actuated: false
    axis: -1
    zero_offset_deg: 15
    link: {mass: 0.29, inertia: 0.020, length: [0, 0.29], com: [0, -0.03]}
"""


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_parameters_of_an_arm_with_signed_offsets_round_trip(tmp_path, rng, backend):
    """The general geometry (docs/spec.md, "Frames"): the next joint and the COM anywhere in the
    link's plane, so their along parts may be negative or zero. What the loader accepts, the
    setter accepts: `robot.params = robot.params` changes nothing."""
    spec = tmp_path / "tsigned2.yaml"
    spec.write_text(SIGNED_ARM)
    robot = underact.load(spec, backend=backend)
    assert robot.params["length"].tolist() == [-0.1, 0.0]
    assert robot.params["com"].tolist() == [-0.05, 0.0]
    q, qd = rng.uniform(-2, 2, (20, 2)), rng.uniform(-2, 2, (20, 2))
    M, b = robot.dynamics(q, qd)
    robot.params = robot.params
    M2, b2 = robot.dynamics(q, qd)
    numpy.testing.assert_array_equal(M2, M)
    numpy.testing.assert_array_equal(b2, b)
    robot.params = {"length": [-0.2, -0.1], "com": [-0.1, 0.05]}
    assert robot.params["length"].tolist() == [-0.2, -0.1]
    assert robot.params["com"].tolist() == [-0.1, 0.05]
    robot.params = {"length": [-0.1, 0.0], "com": [-0.05, 0.0]}  # back: the same numbers again
    numpy.testing.assert_array_equal(robot.dynamics(q, qd)[0], M)
    numpy.testing.assert_array_equal(robot.dynamics(q, qd)[1], b)


def test_a_length_that_puts_the_next_joint_on_the_axis_is_refused(source_dir):
    """An along part of 0 is allowed where the link has an across part (tsigned2 above), not
    where it has none: the next joint would lie on the joint's own axis, as the loader says."""
    robot = underact.load(source_dir / "robots/uarm2.yaml")
    before = robot.mass_matrix([0.3, 0.4])
    with pytest.raises(ValueError) as e:
        robot.params = {"length": [0.26, 0.0]}
    assert str(e.value) == ("params['length'][1]: 0 puts the next joint on joint 'q2''s axis "
                            "(the link has no across part)")
    numpy.testing.assert_array_equal(robot.mass_matrix([0.3, 0.4]), before)


def test_spec_errors_carry_the_command_lines_message(tmp_path, source_dir):
    bad = tmp_path / "bad.yaml"
    bad.write_text((source_dir / "robots/uarm2.yaml").read_text().replace("mass: 0.29",
                                                                          "mass: -0.29"))
    cli = run_underact("eval", bad, "--q", "0,0", "--qd", "0,0")
    assert cli.returncode == 2
    with pytest.raises(underact.SpecError) as e:
        underact.load(bad)
    assert str(e.value) == cli.stderr.strip()
    assert str(e.value) == f"{bad}:12:18: error: joints[1].link.mass: must be positive, got '-0.29'"
    assert isinstance(e.value, ValueError)
    assert (e.value.file, e.value.line, e.value.column) == (str(bad), 12, 18)
    assert e.value.message == "joints[1].link.mass: must be positive, got '-0.29'"
    with pytest.raises(underact.SpecError) as e:
        underact.load(tmp_path / "missing.yaml")
    assert (e.value.line, e.value.column, e.value.message) == (0, 0, "cannot open file")


def test_backend_errors(source_dir):
    with pytest.raises(ValueError) as e:
        underact.load(source_dir / "robots/uarm2.yaml", backend="fast")
    assert str(e.value) == "backend: 'fast' is not a backend (None, 'numeric' or 'generated')"


def test_kernels_are_generated_at_run_time_for_an_arm_not_compiled_in(source_dir, rng):
    """examples/common/myarm.yaml: underact-gen --shared and cc, cached (conftest: a private
    cache), then the same numbers as the numeric model."""
    spec = source_dir / "examples/common/myarm.yaml"
    gen = underact.load(spec, backend="generated")
    num = underact.load(spec, backend="numeric")
    assert gen.backend == "generated"
    q, qd, acc, tau = states(rng, gen, 100)
    numpy.testing.assert_allclose(gen.forward_dynamics(q, qd, tau),
                                  num.forward_dynamics(q, qd, tau), rtol=1e-10, atol=1e-10)
    a, b = gen.joint_torque(q, qd, acc), num.joint_torque(q, qd, acc)
    numpy.testing.assert_allclose(a[0], b[0], rtol=1e-10, atol=1e-10)
    numpy.testing.assert_array_equal(a[1], b[1])
    # Run-time kernels are generated without their derivatives; the numeric model has them.
    with pytest.raises(ValueError, match="generated without their derivatives"):
        gen.derivatives(q, qd, tau)
    assert num.derivatives(q[0], qd[0], tau[0])[2].shape == (gen.n, gen.n)


@pytest.mark.parametrize("backend", ["generated", "numeric"])
def test_threads_share_a_robot(source_dir, rng, backend):
    """Batches release the GIL; calls on one robot from several threads are serialised on its
    workspace, so each gets its own results."""
    robot = underact.load(source_dir / "robots/arm3.yaml", backend=backend)
    inputs = [states(rng, robot, 2000) for _ in range(4)]
    expected = [robot.joint_torque(q, qd, acc) for q, qd, acc, _ in inputs]
    results = [None] * len(inputs)

    def work(i):
        q, qd, acc, _ = inputs[i]
        for _ in range(5):
            results[i] = robot.joint_torque(q, qd, acc)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(inputs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got, want in zip(results, expected):
        numpy.testing.assert_array_equal(got[0], want[0])
        numpy.testing.assert_array_equal(got[1], want[1])


def registry_entries(source_dir):
    """(name, inputs, docstring start) of every entry of runtime/model/kernel_registry.h."""
    text = (source_dir / "runtime/model/kernel_registry.h").read_text()
    block = text[text.index("#define UNDERACT_KERNELS(X)"):text.index("/* clang-format on */")]
    return re.findall(r'X\((\w+), "([^"]*)", "[^"]*", \d, \d, \w+, "[^"]*",\s*\\?\s*"([^"]{1,30})',
                      block)


@pytest.mark.parametrize("backend", ["numeric", "generated"])
def test_every_registry_kernel_is_a_method(source_dir, rng, backend):
    entries = registry_entries(source_dir)
    assert len(entries) == 15
    robot = underact.load(source_dir / "robots/uarm2.yaml", backend=backend)
    for name, inputs, doc in entries:
        method = getattr(robot, name)
        assert method.__doc__ is not None and doc in method.__doc__, name
        assert f"{name}(self: " in method.__doc__
        for a in inputs.split():
            assert f"{a}: object" in method.__doc__, (name, a)
        widths = {"q": robot.n, "qd": robot.n, "tau": robot.n, "qdd": robot.n}
        args = [rng.uniform(-1, 1, (4, widths.get(a, robot.r))) for a in inputs.split()]
        if name == "tip_rotation":  # a spatial arm's kernel: uarm2 is planar
            with pytest.raises(ValueError, match="planar"):
                method(*args)
            continue
        assert method(*args) is not None
        with pytest.raises(TypeError):
            method(*args[:-1])


def five_point(f, x):
    """d f / d x at x by the five-point central difference, column j with step h a power of two
    near 1e-3 max(1, |x_j|): numeric_model.h's central_differences."""
    columns = []
    for j in range(len(x)):
        h = 2.0 ** numpy.floor(numpy.log2(1e-3 * max(1.0, abs(x[j]))))

        def at(step):
            y = x.copy()
            y[j] += step
            return f(y)

        columns.append((8 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12 * h))
    return numpy.stack(columns, axis=1)


# spatial4's compiled kernels are generated without their derivatives (robots/CMakeLists.txt):
# its numeric model's; the generated spatial derivatives are tested in C++ (tspatial3).
@pytest.mark.parametrize("name, backend", [("arm3", "generated"), ("arm3", "numeric"),
                                           ("spatial4", "numeric")])
def test_derivatives_are_those_of_the_forward_dynamics(source_dir, rng, name, backend):
    """robot.derivatives(q, qd, tau) = (d qdd / dq, d qdd / dqd, M^-1): against central
    differences of robot.forward_dynamics (relative 1e-6 of each matrix's scale), one state and
    a batch; robot.inverse_dynamics_derivatives' d tau / dqd against that of b."""
    files = {"arm3": "robots/arm3.yaml", "spatial4": "robots/spatial4.urdf"}
    robot = underact.load(source_dir / files[name], backend=backend)
    n = robot.n
    q, qd, _, tau = states(rng, robot, 3)
    dq, dqd, minv = robot.derivatives(q, qd, tau)
    assert dq.shape == dqd.shape == minv.shape == (3, n, n)

    def close(a, b, tol):
        numpy.testing.assert_allclose(a, b, rtol=0, atol=tol * numpy.max(numpy.abs(b)))

    for k in range(3):
        for a, b in zip(robot.derivatives(q[k], qd[k], tau[k]), (dq[k], dqd[k], minv[k])):
            close(a, b, 1e-12)
        numpy.testing.assert_allclose(minv[k] @ robot.mass_matrix(q[k]), numpy.eye(n), atol=1e-9)
        close(dq[k], five_point(lambda x: robot.forward_dynamics(x, qd[k], tau[k]), q[k]), 1e-6)
        close(dqd[k], five_point(lambda x: robot.forward_dynamics(q[k], x, tau[k]), qd[k]), 1e-6)
    qdd = rng.uniform(-5, 5, n)
    dtau_dq, dtau_dqd = robot.inverse_dynamics_derivatives(q[0], qd[0], qdd)
    assert dtau_dq.shape == dtau_dqd.shape == (n, n)
    # d tau / dqd of M qdd + b at qdd: that of b alone (M does not depend on qd).
    close(dtau_dqd, five_point(lambda x: robot.bias(q[0], x), qd[0]), 1e-6)


def test_linearize_is_the_jacobian_of_the_state_equation(source_dir):
    """robot.linearize: A and B of x' = (qd, qdd(q, qd, tau)) against five-point differences of
    robot.forward_dynamics, B holding the actuated joints' columns only; braked joints leave the
    state; dt gives the zero-order-hold pair (A_d = exp(A dt)); bad arguments are
    ValueErrors naming them."""
    robot = underact.load(source_dir / "robots/uarm2.yaml")  # q1 actuated, q2 passive
    q, qd, tau = numpy.array([0.4, -0.3]), numpy.array([0.5, -1.0]), numpy.array([0.7])
    lin = robot.linearize(q, qd, tau)
    assert lin["joints"] == ("q1", "q2") and lin["inputs"] == ("q1",)
    assert lin["A"].shape == (4, 4) and lin["B"].shape == (4, 1) and lin["dt"] is None
    assert lin["derivatives"] == "kernels"
    full = numpy.array([tau[0], 0.0])

    def f(x):
        return numpy.concatenate([x[2:], robot.forward_dynamics(x[:2], x[2:], full)])

    x = numpy.concatenate([q, qd])
    numpy.testing.assert_allclose(lin["A"], five_point(f, x), rtol=0, atol=1e-6 * numpy.abs(lin["A"]).max())
    minv = numpy.linalg.inv(robot.mass_matrix(q))
    numpy.testing.assert_allclose(lin["B"][2:, 0], minv[:, 0], rtol=1e-9)
    numpy.testing.assert_allclose(lin["B"][:2, 0], 0.0)
    numpy.testing.assert_allclose(lin["qdd"], robot.forward_dynamics(q, qd, full), rtol=1e-9)
    assert lin["controllability"]["rank"] == lin["controllability"]["size"] == 4

    braked = robot.linearize(q, None, tau, braked=["q2"])
    assert braked["joints"] == ("q1",) and braked["A"].shape == (2, 2)
    assert robot.linearize(q, None, tau, braked=[1])["joints"] == ("q1",)

    dt = 1e-4
    discrete = robot.linearize(q, qd, tau, dt=dt)
    assert discrete["dt"] == dt
    # exp(A dt) by its Taylor series to the third order: the rest is below 1e-12 here.
    a = lin["A"] * dt
    numpy.testing.assert_allclose(discrete["A"], numpy.eye(4) + a + a @ a / 2 + a @ a @ a / 6,
                                  rtol=0, atol=1e-12)

    with pytest.raises(ValueError, match="q: expected 2 numbers"):
        robot.linearize([0.1])
    with pytest.raises(ValueError, match="braked: 'q9' is no joint"):
        robot.linearize(q, braked=["q9"])
    with pytest.raises(ValueError, match="passive"):
        robot.linearize(q, braked=["q1"])
    with pytest.raises(ValueError, match="dt: expected a period > 0"):
        robot.linearize(q, dt=0.0)


def test_load_with_derivatives_generates_them_for_an_arm_not_compiled_in(source_dir, tmp_path):
    """An arm not compiled in: its run-time kernels have no derivative kernels (a ValueError
    saying how to get them, linearize differentiates M and b) unless loaded with
    derivatives=True (then they are the kernels' own and equal the compiled-in uarm2's)."""
    spec = tmp_path / "pend.yaml"
    spec.write_text((source_dir / "robots/uarm2.yaml").read_text().replace("name: uarm2",
                                                                           "name: pend"))
    q, qd, tau = [0.4, -0.3], [0.5, -1.0], [0.7, 0.0]
    plain = underact.load(spec)
    assert plain.backend == "generated"
    with pytest.raises(ValueError, match=r"derivatives=True"):
        plain.derivatives(q, qd, tau)
    assert plain.linearize(q, qd, tau[:1])["derivatives"] == "central differences"
    robot = underact.load(spec, derivatives=True)
    assert robot.backend == "generated"
    assert robot.linearize(q, qd, tau[:1])["derivatives"] == "kernels"
    compiled = underact.load(source_dir / "robots/uarm2.yaml")
    for a, b in zip(robot.derivatives(q, qd, tau), compiled.derivatives(q, qd, tau)):
        numpy.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-13)
