
,omp:e so{panels: [title: fig04a, fiformats: ]04b, fig04a]}
