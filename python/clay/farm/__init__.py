# SPDX-License-Identifier: Apache-2.0
"""clay.farm: ``clay farm``, clay's frame work as chunks on a Dask cluster (docs/farm.md).

- clay.farm.cli: the ``clay-farm`` console script (what ``clay farm`` runs) and its options
- clay.farm.bake, clay.farm.map: the two verbs, each making a clay.farm.plan.Plan
- clay.farm.chunks: frame ranges, their split into chunks and the {frames} placeholders
- clay.farm.outputs: a job's output files (resume) and lost workers' temporaries
- clay.farm.cluster: the Dask scheduler or local cluster, and the workers' check
- clay.farm.job: the chunks as Dask tasks, retries and cancellation
- clay.farm.task: what runs on a worker: one chunk's clay command
- clay.farm.progress: the status lines and summary

Nothing here imports Dask until a job runs.
"""
