# Published numbers of the paper (seed/000_5df068b1fd522edd.txt), transcribed by
# hand. Read by common/experiment (paper_reference.h); a bad entry is a one-line
# error "FILE: key: problem", exit code 2. Percentages, except in Tables II/III.
#
# Table I (seed lines 453-484): increase of the TS quality of GO planned with
# the task metric over GO planned with epsilon. Table IV (lines 795-867):
# (rho_method - rho_GO)/rho_GO. The text extraction interleaved the columns; the
# assignment below is the one whose averages match the printed "Avg" values (box
# 25 %, aeroplane 37.62 %; Table IV averages) and the text (box T3/T5 and
# aeroplane T1/T6 are the largest/smallest increases; "9 out of 12 cases > 10 %").
table1:
  box:       {T1: 17.50, T2: 38.50, T3: 40.58, T4: 14.78, T5: 2.40, T6: 38.50, avg: 25.0}
  aeroplane: {T1: 72.97, T2: 38.70, T3: 36.38, T4: 72.97, T5: 4.70, T6: 0.0, avg: 37.62}
table4:
  box:
    DI: {T1: -13.0, T2: -23.40, T3: -31.33, T4: -25.16, T5: -1.24, T6: -23.40, avg: -19.60}
    DA: {T1: -4.90, T2: -4.63, T3: -13.62, T4: -12.08, T5: -1.62, T6: -4.63, avg: -6.90}
    DE: {T1: -1.17, T2: 0.0, T3: -0.01, T4: 0.0, T5: 0.0, T6: 0.0, avg: -0.19}
  aeroplane:
    DI: {T1: -79.07, T2: -47.37, T3: -85.70, T4: -79.07, T5: -66.42, T6: -31.99, avg: -64.93}
    DA: {T1: -39.77, T2: 0.0, T3: -33.22, T4: -39.82, T5: -0.48, T6: -26.16, avg: -23.24}
    DE: {T1: 0.0, T2: 0.0, T3: 0.0, T4: 0.0, T5: -0.48, T6: -23.61, avg: -4.01}
# Sign tests reported in the text: TS vs NTS GO p < 0.001; DA, DE vs DI p < 0.001;
# DE vs GO p = 0.125.
#
# Tables II and III (seed lines 574-645 and 646-717, each ending in its
# caption): the paper's largest (II) and smallest (III) Table I case of
# each object (box T3 and aeroplane T1; box T5 and aeroplane T6, as the text of
# Sec. V-A says), with columns GO, DI, DA, DE and, per object, two row groups:
#   "<object> / No task": a "Grasp Config." row (Fig. 4 panel for GO, "Refer to
#     [18]" for DI-DE) and one unlabelled row of four numbers: the epsilon of the
#     grasp each approach planned with epsilon (key `epsilon`). The row label is
#     lost in the extraction, as every epsilon symbol is (the prose reads "the
#     epsilon () metric"); the numbers are in the order printed, GO, DI, DA, DE,
#     with the merged "Refer to [18]" cell's two lines interleaved between them.
#     Not cross-checkable against another table; the DI/DA order is the print
#     order. The row does not depend on the task, so Tables II and III repeat it.
#   "<object> / Task k": "rho / TS" (key `rho_ts`: rho_Tk of the grasp planned
#     with Tk) and "rho / NTS" (key `rho_nts`: rho_Tk of the grasp planned with
#     epsilon), the shaded cells the text names ("the task specific quality for
#     task specific (TS) and non task specific (NTS) planners").
# The extraction prints the box cases row by row (four configurations, four
# rho/TS, four rho/NTS) and the aeroplane cases column by column (configuration,
# rho/TS, rho/NTS per approach). Both readings are checked against Tables I and
# IV (test PaperReference.TablesIIAndIIIAgreeWithTablesIAndIV): GO rho_ts /
# rho_nts - 1 is the Table I entry, and (method rho_ts - GO rho_ts) / GO rho_ts
# the Table IV entry, each within 0.01 points (the printed rounding). The
# method's rho_nts values are checked by nothing else.
# Ambiguous, transcribed as printed:
#   - aeroplane T1, DA and DE rho_nts: printed 0.001983, ten times below GO's
#     0.01983 (all four approaches have epsilon 0.1438 there); possibly a typo
#     for 0.01983.
#   - box T5 DI rho_ts 0.0388 has three digits; with it Table IV's -1.24 % comes
#     out -1.25 % (DA: -1.63 % against the printed -1.62 %).
table2:
  box:
    task: T3
    GO: {epsilon: 0.2394, rho_ts: 0.10407, rho_nts: 0.07403}
    DI: {epsilon: 0.1559, rho_ts: 0.07146, rho_nts: 0.04608}
    DA: {epsilon: 0.2262, rho_ts: 0.08989, rho_nts: 0.08753}
    DE: {epsilon: 0.2394, rho_ts: 0.10406, rho_nts: 0.08885}
  aeroplane:
    task: T1
    GO: {epsilon: 0.1438, rho_ts: 0.0343, rho_nts: 0.01983}
    DI: {epsilon: 0.1438, rho_ts: 0.00718, rho_nts: 0.00718}
    DA: {epsilon: 0.1438, rho_ts: 0.02066, rho_nts: 0.001983}
    DE: {epsilon: 0.1438, rho_ts: 0.0343, rho_nts: 0.001983}
table3:
  box:
    task: T5
    GO: {epsilon: 0.2394, rho_ts: 0.03929, rho_nts: 0.03837}
    DI: {epsilon: 0.1559, rho_ts: 0.0388, rho_nts: 0.03189}
    DA: {epsilon: 0.2262, rho_ts: 0.03865, rho_nts: 0.03848}
    DE: {epsilon: 0.2394, rho_ts: 0.03929, rho_nts: 0.03896}
  aeroplane:
    task: T6
    GO: {epsilon: 0.1438, rho_ts: 0.0498, rho_nts: 0.0498}
    DI: {epsilon: 0.1438, rho_ts: 0.03387, rho_nts: 0.0224}
    DA: {epsilon: 0.1438, rho_ts: 0.03677, rho_nts: 0.0498}
    DE: {epsilon: 0.1438, rho_ts: 0.03804, rho_nts: 0.0498}
