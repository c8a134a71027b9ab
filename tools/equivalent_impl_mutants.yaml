# Implementation mutants (tools/impl_mutants.py) that are equivalent: the mutated code behaves
# exactly like the original, so no test or invariant can kill it.
#
# One entry per mutant:   <mutant id>: <why it changes no observable behaviour (> 20 characters)>
# Ids come from `python tools/impl_mutants.py list`; they hold no line numbers and follow the
# code (an id disappears when the mutated code changes, and tests/fsm/test_impl_mutants.py then
# asks for the entry to be removed). Prefer a new test or invariant over an entry here.
