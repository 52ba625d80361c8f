"""A swarm of raw WebSocket clients for the load test, run as its own process.

The clients live outside the test process so that reading 20 streams does not compete for the
lab's GIL (browsers in other tabs or on other machines would not either). One asyncio loop
serves them all; every 0.2 s the swarm writes each client's message count and the age of its
last message to a JSON file. A line ``vanish K`` on stdin drops the first K connections
without a closing handshake.

    python swarm.py WS_URL CLIENTS STATUS_FILE
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
import time

import viser
from websockets.asyncio.client import connect

PROTOCOL = f"viser-v{viser.__version__}"


async def client(url: str, index: int, counts: list[int], last: list[float],
                 connections: dict) -> None:
    async with connect(url, subprotocols=[PROTOCOL], max_size=None, open_timeout=30) as ws:
        connections[index] = ws
        try:
            async for _ in ws:
                counts[index] += 1
                last[index] = time.monotonic()
        except Exception:
            pass


async def main(url: str, n: int, status: str) -> None:
    counts, last, connections = [0] * n, [time.monotonic()] * n, {}
    tasks = [asyncio.create_task(client(url, i, counts, last, connections)) for i in range(n)]
    loop = asyncio.get_running_loop()
    reader = asyncio.StreamReader()
    await loop.connect_read_pipe(lambda: asyncio.StreamReaderProtocol(reader), sys.stdin)
    vanished: set[int] = set()

    async def commands() -> None:
        while line := (await reader.readline()).decode().split():
            if line[0] == "vanish":
                for i in range(int(line[1])):
                    if i in connections:
                        connections[i].transport.abort()
                        vanished.add(i)

    command_task = asyncio.create_task(commands())
    while not command_task.done():
        now = time.monotonic()
        record = {"counts": counts, "ages": [now - t for t in last],
                  "errors": [repr(t.exception()) for i, t in enumerate(tasks)
                             if i not in vanished and t.done() and t.exception()]}
        with open(status + ".tmp", "w") as f:
            json.dump(record, f)
        os.replace(status + ".tmp", status)
        await asyncio.sleep(0.2)
    for t in tasks:
        t.cancel()


if __name__ == "__main__":
    asyncio.run(main(sys.argv[1], int(sys.argv[2]), sys.argv[3]))
