"""The base every layer imports and that imports nothing of splt-bench's: the agent contract and
action checks, errors, seed streams, versions, atomic io, data-folder lookup, name resolution."""
