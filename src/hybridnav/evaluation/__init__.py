"""Evaluation: what a set of episodes says, with its uncertainty (rates with Wilson
intervals, summaries merged from parallel shards), and later the failure analysis.

Imports only the wings below it: `records`, `world`, `task`, `planning`, `sim`, `learning`.
"""
