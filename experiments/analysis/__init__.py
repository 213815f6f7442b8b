"""One study's questions, beside the harness: where the navigation robots lose time
(time_loss), whether the cars see each other (visibility) and act on their index
(index_swap), how often IDRL switches targets (idrl_switching), MADDPG on simple_spread
(maddpg_check), and the transport and coverage diagnoses (transport, coverage). Each is a
``python -m`` module with a Makefile target of the same name."""
