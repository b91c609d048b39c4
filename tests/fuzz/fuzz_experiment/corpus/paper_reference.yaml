# Published numbers of the paper (seed/000_5df068b1fd522edd.txt), transcribed by
# hand. The text extraction interleaved the columns; the assignment below is the
# one whose averages match the printed "Avg" values (box 25 %, aeroplane
# 37.62 %; Table IV averages) and the text (box T3/T5 and aeroplane T1/T6 are
# the largest/smallest increases; "9 out of 12 cases > 10 %").
# Percentages. Table I: increase of the TS quality of GO planned with the task
# metric over GO planned with epsilon. Table IV: (rho_method - rho_GO)/rho_GO.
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
