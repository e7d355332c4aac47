"""The GIL is released around long calls: a Python thread keeps running
while analyze works in another."""
import threading
import time

import numpy as np

import eigenhand


def big_pool(gripper, household, copies):
    """The household pool repeated `copies` times (fresh ids)."""
    offsets = household.contact_offsets
    counts = np.diff(offsets)
    reps = np.tile(counts, copies)
    return eigenhand.Pool.from_arrays(
        gripper,
        joints=np.tile(household.postures, (copies, 1)),
        contact_offsets=np.concatenate([[0], np.cumsum(reps)]),
        links=household.contact_links * copies,
        positions=np.tile(household.contact_positions, (copies, 1)),
        normals=np.tile(household.contact_normals, (copies, 1)),
        friction=np.tile(household.contact_friction, copies),
        model=household.contact_models * copies,
        torsion=np.tile(household.contact_torsion, copies),
        object_origins=np.tile(household.object_origins, (copies, 1)),
        ids=[f"{i}-{c}" for c in range(copies) for i in household.ids])


def test_a_counter_thread_advances_while_analyze_runs(gripper, household):
    pool = big_pool(gripper, household, 40)
    ticks = []
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=counter)
    t.start()
    try:
        start = time.monotonic()
        result = eigenhand.analyze(gripper, pool, threads=1)
        end = time.monotonic()
    finally:
        stop.set()
        t.join()
    assert len(result) == 40 * len(household)
    during = [x for x in ticks if start < x < end]
    # Holding the GIL would leave no tick inside the call; a 1 ms sleeper
    # gets many in a call of tens of milliseconds.
    assert end - start > 0.02
    assert len(during) >= 5, (len(during), end - start)


def test_two_analyses_in_two_threads_agree_with_one(gripper, household):
    pool = big_pool(gripper, household, 10)
    results = [None, None]

    def work(k):
        results[k] = eigenhand.analyze(gripper, pool, threads=1)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0].to_json() == results[1].to_json()
