"""The lab's event relay: the engine's frequent events coalesced, the others in order."""

from __future__ import annotations

import threading

from conftest import wait_until

from creepture_lab.lab.relay import EventRelay


def collect(every: float) -> tuple[EventRelay, list[tuple[str, object]]]:
    got: list[tuple[str, object]] = []
    return EventRelay(lambda e, p: got.append((e, p)), every=every), got


def test_frequent_events_are_coalesced_to_the_latest_and_the_first_is_at_once():
    relay, got = collect(every=60.0)  # no second frequent delivery within the test
    relay("status", 0)
    wait_until(lambda: got == [("status", 0)], 10, what="the first status at once")
    for k in range(1, 100):
        relay("status", k)
        relay("generation", k)
    relay("reset", "run-002")  # not frequent: delivered now, after what came before it
    wait_until(lambda: len(got) == 4, 10, what="the reset")
    assert got == [("status", 0), ("status", 99), ("generation", 99), ("reset", "run-002")]
    relay.close()


def test_everything_is_delivered_in_order_on_the_relays_thread():
    threads: set[str] = set()
    got: list[str] = []

    def deliver(event: str, payload: object) -> None:
        threads.add(threading.current_thread().name)
        got.append(event)

    relay = EventRelay(deliver, every=0.01)
    for event in ("config", "status", "favourites", "generation", "population", "best"):
        relay(event, None)
    assert relay.flush()
    assert got == ["config", "status", "favourites", "generation", "population", "best"]
    assert threads == {"lab-events"}
    relay.close()


def test_a_failing_panel_does_not_stop_the_relay():
    got: list[object] = []

    def deliver(event: str, payload: object) -> None:
        if payload == "bad":
            raise RuntimeError("a panel's trouble")
        got.append(payload)

    relay = EventRelay(deliver, every=0.01)
    relay("config", "bad")
    relay("config", "good")
    assert relay.flush() and got == ["good"]
    relay.close()
