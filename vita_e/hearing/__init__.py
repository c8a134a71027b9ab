"""Hearing: what turns a person's voice into events for the core. Today the model-free stop
path (:mod:`vita_e.hearing.stop_detector`) over transcribed text."""
