"""Closed-loop scenario tests run: a policy driven through a scenario's episodes in the Gymnasium
environment (:mod:`simlidar.closedloop.runner`), the reports and failure GIFs
(:mod:`simlidar.closedloop.report`), and ``simlidar closed-loop`` (:mod:`simlidar.closedloop.commands`).

Above :mod:`simlidar.envs` and :mod:`simlidar.policies`; what an episode is judged by is
:mod:`simlidar.episode`, below them all.
"""
