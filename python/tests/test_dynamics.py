"""Dynamics from Python checked against each other: ABA against H^-1 (tau - h) from CRBA and RNEA, RNEA against
ABA, the recursive operational-space quantities against the closed-form ones."""
import numpy as np

import gaittune


def random_state(robot, rng, spread=0.15):
    q = np.zeros(robot.nq)
    q[:3] = rng.uniform(-1, 1, 3)
    quat = rng.normal(size=4)
    q[3:7] = quat / np.linalg.norm(quat)
    q[7:] = robot.stand_pose + rng.uniform(-spread, spread, robot.nv - 6)
    v = rng.uniform(-1, 1, robot.nv)
    return q, v


def rel(a, b):
    return np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-300)


def test_robot(robot):
    assert robot.nv == 18 and robot.nq == 19
    assert len(robot.joint_names) == 12
    assert 70 < robot.mass < 80  # the built-in quadruped is 76 kg (docs)
    assert len(robot.feet) == 4


def test_aba_is_inverse_of_crba_and_rnea(robot):
    rng = np.random.default_rng(1)
    for _ in range(20):
        q, v = random_state(robot, rng)
        tau = rng.uniform(-50, 50, robot.nv)
        H = gaittune.crba(robot, q)
        h = gaittune.rnea(robot, q, v, np.zeros(robot.nv))
        a = gaittune.aba(robot, q, v, tau)
        assert H.shape == (robot.nv, robot.nv)
        assert np.abs(H - H.T).max() <= 1e-12 * np.abs(H).max()
        np.linalg.cholesky(H)  # positive definite
        expected = np.linalg.solve(H, tau - h)
        assert rel(a, expected) < 1e-9
        assert rel(gaittune.rnea(robot, q, v, a), tau) < 1e-9


def test_open_chain_recursive_matches_closed_form(robot):
    rng = np.random.default_rng(2)
    contacts = [robot.feet[0], robot.feet[3]]  # a trot's diagonal pair
    for _ in range(10):
        q, v = random_state(robot, rng)
        forces = rng.uniform(-100, 400, (2, 3))
        rec = gaittune.osc_open_recursive(robot, q, v, contacts, forces)
        cf = gaittune.osc_open_closed_form(robot, q, v, contacts, forces)
        for key in ("Lambda", "JbarT", "b"):
            assert rel(rec[key], cf[key]) < 1e-10, key
        # without contacts the task-space inertia is the torso's articulated inertia: (J H^-1 J^T)^-1 with J the
        # base's columns of the identity, i.e. the inverse of H^-1's 6x6 base block
        free = gaittune.osc_open_recursive(robot, q, v)
        Hinv = np.linalg.inv(gaittune.crba(robot, q))
        assert rel(free["Lambda"], np.linalg.inv(Hinv[:6, :6])) < 1e-9


def test_closed_chain_recursive_matches_closed_form(robot):
    rng = np.random.default_rng(3)
    contacts = [robot.feet[0], robot.feet[3]]
    for _ in range(10):
        q, v = random_state(robot, rng)
        v = gaittune.pin_contacts(robot, q, v, contacts)
        assert gaittune.max_contact_speed(robot, q, v, contacts) < 1e-9
        rec = gaittune.osc_closed_recursive(robot, q, v, contacts)
        cf = gaittune.osc_closed_closed_form(robot, q, v, contacts)
        # the recursive closed chain pins the feet through a big ground mass (Eq. 58): O(sqrt(eps)) relative
        for key in ("Lambda", "JtildeT", "b"):
            assert rel(rec[key], cf[key]) < 1e-5, key
