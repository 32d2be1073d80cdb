"""The physics both theories share: the material of Table 1, the basal and wall friction laws, the
Bagnold profile and the dimensional channel (§2, §4, §5).
"""
