"""The event options every scene command takes: the keys and clicks replayed before the frame."""
from __future__ import annotations


def add_event_arguments(parser) -> None:
    parser.add_argument("--keys", default="", help="keys to replay first, e.g. ts or <F1>")
    parser.add_argument("--clicks", type=int, default=0, help="left clicks to replay (default 0)")
