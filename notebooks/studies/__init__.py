"""The studies of the notebooks: what is particular to this repository's records and runs.

Not part of the installed package. :mod:`.paths` anchors the repository's folders,
:mod:`.comparison` holds which measured record fits which rig and the model cases of the records,
:mod:`.dataset` the design and data card of the labelled synthetic data set (``make dataset``),
:mod:`.prediction` notebook 17's fit set, unpublished ranges and predictions with a band.
The notebooks import it from their own folder; tests and tools put ``notebooks/`` on the path.
"""
