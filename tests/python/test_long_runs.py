"""Long loops and threads: 2,000 frames from one reused Renderer keep the process's resident
memory flat, and 4 Python threads rendering at once get exactly the frames one thread gets."""

import threading

import numpy as np

import phong


def resident_bytes():
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096


def test_2000_frames_hold_memory_flat(backend):
    renderer = phong.Renderer(backend, threads=1)
    scene = phong.builtin("teapot", level=4)
    first = renderer.render(scene, 32, 24)
    for _ in range(200):  # warm-up: caches, programs, the allocator's pools
        renderer.render(scene, 32, 24)
    before = resident_bytes()
    for i in range(2000):
        scene.camera.eye = (30 + i % 7, 30, 30)  # the scene changes between frames, as in a loop
        frame = renderer.render(scene, 32, 24)
    growth = resident_bytes() - before
    assert growth < 5 * 1024 * 1024, f"resident memory grew by {growth / 1e6:.1f} MB over 2,000 frames"
    scene.camera.eye = (30, 30, 30)
    assert np.array_equal(renderer.render(scene, 32, 24), first) and frame.shape == (24, 32, 4)


def views(count):
    """`count` different scenes: the teapot seen from around it."""
    scenes = []
    for i in range(count):
        scene = phong.builtin("teapot", level=8)
        angle = 2 * np.pi * i / count
        scene.camera.eye = (40 * np.cos(angle), 25, 40 * np.sin(angle))
        scenes.append(scene)
    return scenes


def test_four_threads_render_what_one_thread_renders(backend):
    scenes = views(8)
    alone = phong.Renderer(backend, threads=1)
    expected = [alone.render(s, 96, 72) for s in scenes]
    results = {}
    errors = []
    start = threading.Barrier(4)

    def work(index):
        try:
            renderer = phong.Renderer(backend, threads=1)  # one each: they draw in parallel
            start.wait()
            for round_ in range(3):
                for j, scene in enumerate(scenes):
                    results[(index, round_, j)] = renderer.render(scene, 96, 72)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not errors and len(results) == 4 * 3 * len(scenes)
    for (index, round_, j), frame in results.items():
        assert np.array_equal(frame, expected[j]), (index, round_, j)


def test_threads_sharing_one_renderer_take_turns(backend):
    scenes = views(4)
    shared = phong.Renderer(backend, threads=2)
    expected = [shared.render(s, 64, 48) for s in scenes]
    out = [None] * 4
    threads = [threading.Thread(target=lambda i=i: out.__setitem__(i, shared.render(scenes[i], 64, 48)))
               for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert all(np.array_equal(a, b) for a, b in zip(out, expected))
